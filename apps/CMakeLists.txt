# The CLI's commands as an object library, so that a test build can link the same CLI with its
# own extensions (tests/extensions/: porca_toys).
add_library(porca_cli OBJECT porca.cpp cmd_crowd.cpp cmd_run.cpp cmd_render.cpp cmd_path.cpp cmd_despot_bench.cpp
  cmd_bench.cpp cmd_predict.cpp cmd_belief.cpp cmd_planner_bench.cpp cmd_import.cpp cmd_docs.cpp)
target_link_libraries(porca_cli PUBLIC porca_bench porca_planners porca_sim porca_rocksample CLI11::CLI11 OpenMP::OpenMP_CXX
  PRIVATE porca_flags)

add_executable(porca)
target_link_libraries(porca PRIVATE porca_cli porca_flags)
