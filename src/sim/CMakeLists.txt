# The simulated world, scenarios, the vehicle, metrics and one trial; also our file formats.
# Every source file here (a new planner, model or metric is one file: CONTRIBUTING.md).
file(GLOB_RECURSE porca_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(porca_sim STATIC ${porca_sim_sources})
target_include_directories(porca_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/porca>)
target_compile_definitions(porca_sim PRIVATE PORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(porca_sim PUBLIC porca_models porca_core box2d::box2d
  PRIVATE porca_flags)
