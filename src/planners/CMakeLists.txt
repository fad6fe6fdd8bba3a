# Path and speed planners: the baselines, hybrid A*, the intention POMDP and DESPOT.
add_library(porca_planners STATIC
  path/distance_grid.cpp
  path/dubins.cpp
  path/hybrid_astar.cpp
  const_speed.cpp
  dynamic_hybrid_astar.cpp
  planner_spec.cpp
  planner_params.cpp
  pomdp/belief.cpp
  pomdp/driving_pomdp.cpp
  pomdp/pomdp_planner.cpp
  reactive.cpp
  registry.cpp
  trial_setup.cpp)
target_include_directories(porca_planners PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(porca_planners PUBLIC porca_sim OpenMP::OpenMP_CXX PRIVATE porca_flags)
