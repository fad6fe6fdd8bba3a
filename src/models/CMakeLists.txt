# Motion models: Eigen only (no Box2D, no JSON, no I/O, no global state).
add_library(porca_models STATIC
  agent_grid.cpp
  agent_kd_tree.cpp
  linear_program.cpp
  motion_model.cpp
  obstacle_set.cpp
  orca.cpp
  patience.cpp
  porca.cpp
  simple_models.cpp
  social_force.cpp
  swept_contact.cpp
  velocity_obstacle.cpp)
target_include_directories(porca_models PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(porca_models PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE porca_flags)
