# libFuzzer targets (clang only: cmake --preset fuzz). Every target takes bytes and must turn bad
# input into InputError; run them with scripts/fuzz.sh TARGET SECONDS.
set(PORCA_FUZZ_TARGETS fuzz_scenario fuzz_agents_csv fuzz_obstacles fuzz_trajectories fuzz_results fuzz_trace
  fuzz_trials_record fuzz_flags)
foreach(t ${PORCA_FUZZ_TARGETS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE porca_bench porca_flags)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${t} PRIVATE PORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
