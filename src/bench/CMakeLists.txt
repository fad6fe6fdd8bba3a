# The benchmark engine: plans of many trials, seeds, OpenMP across trials, MPI ranks and shards,
# the trial store, summaries with intervals, sweeps, the belief and planner benchmarks, the
# regression check and the generated docs.
add_library(porca_bench STATIC absent_planner.cpp belief_eval.cpp bench.cpp directory_lock.cpp field_docs.cpp mpi_runner.cpp plan.cpp
  store.cpp planner_bench.cpp regression.cpp sweep.cpp summary.cpp)
target_include_directories(porca_bench PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/porca>)
target_compile_definitions(porca_bench PRIVATE PORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(porca_bench PUBLIC porca_planners porca_data porca_viz OpenMP::OpenMP_CXX PRIVATE porca_flags)

# The MPI runner, when MPI is there (Debian: libopenmpi-dev openmpi-bin).
if(PORCA_MPI)
  target_link_libraries(porca_bench PUBLIC MPI::MPI_CXX)
  target_compile_definitions(porca_bench PRIVATE PORCA_WITH_MPI)
endif()
