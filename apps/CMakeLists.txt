add_executable(porca porca.cpp cmd_crowd.cpp cmd_run.cpp cmd_render.cpp cmd_path.cpp cmd_despot_bench.cpp cmd_bench.cpp cmd_predict.cpp cmd_belief.cpp cmd_planner_bench.cpp cmd_import.cpp cmd_docs.cpp)
target_link_libraries(porca PRIVATE porca_bench porca_planners porca_sim CLI11::CLI11 porca_flags)
target_link_libraries(porca PRIVATE OpenMP::OpenMP_CXX)
