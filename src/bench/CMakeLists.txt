# Many trials: seeds, OpenMP across trials, aggregation, JSON/CSV/JSONL writers.
add_library(porca_bench STATIC belief_eval.cpp bench.cpp directory_lock.cpp mpi_runner.cpp plan.cpp store.cpp render.cpp planner_bench.cpp plot.cpp regression.cpp sweep.cpp predict.cpp stats.cpp summary.cpp trajectories.cpp)
target_include_directories(porca_bench PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(porca_bench PRIVATE PORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(porca_bench PUBLIC porca_planners OpenMP::OpenMP_CXX PRIVATE porca_flags)

# The MPI runner, when MPI is there (Debian: libopenmpi-dev openmpi-bin).
if(PORCA_MPI)
  target_link_libraries(porca_bench PUBLIC MPI::MPI_CXX)
  target_compile_definitions(porca_bench PRIVATE PORCA_WITH_MPI)
endif()
