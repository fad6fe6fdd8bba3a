# Many trials: seeds, OpenMP across trials, aggregation, JSON/CSV/JSONL writers.
add_library(porca_bench STATIC belief_eval.cpp bench.cpp directory_lock.cpp field_docs.cpp mpi_runner.cpp plan.cpp store.cpp render.cpp replay.cpp planner_bench.cpp import.cpp plot.cpp regression.cpp sweep.cpp predict.cpp summary.cpp trajectories.cpp)
target_include_directories(porca_bench PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

# The replay page (replay_page.html) compiled in as one raw string literal, so that `porca
# replay` needs no file beside the binary.
set(REPLAY_PAGE ${CMAKE_CURRENT_SOURCE_DIR}/replay_page.html)
set(REPLAY_PAGE_INC ${CMAKE_CURRENT_BINARY_DIR}/replay_page.inc)
add_custom_command(OUTPUT ${REPLAY_PAGE_INC}
  COMMAND ${CMAKE_COMMAND} -DIN=${REPLAY_PAGE} -DOUT=${REPLAY_PAGE_INC} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${REPLAY_PAGE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "Embedding the replay page")
target_sources(porca_bench PRIVATE ${REPLAY_PAGE_INC})
target_compile_definitions(porca_bench PRIVATE PORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(porca_bench PUBLIC porca_planners OpenMP::OpenMP_CXX PRIVATE porca_flags)

# The MPI runner, when MPI is there (Debian: libopenmpi-dev openmpi-bin).
if(PORCA_MPI)
  target_link_libraries(porca_bench PUBLIC MPI::MPI_CXX)
  target_compile_definitions(porca_bench PRIVATE PORCA_WITH_MPI)
endif()
