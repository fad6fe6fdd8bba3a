# The simulated world, scenarios, the vehicle, metrics and one trial; also our file formats.
add_library(porca_sim STATIC
  crowd_file.cpp
  crowd_sim.cpp
  metrics.cpp
  model_specs.cpp
  path.cpp
  scenario.cpp
  scenario_fields.cpp
  scenario_settings.cpp
  trial.cpp
  world.cpp)
target_include_directories(porca_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(porca_sim PRIVATE PORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(porca_sim PUBLIC porca_models porca_core box2d::box2d
  PRIVATE porca_flags)
