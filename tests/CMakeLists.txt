include(GoogleTest)

# One test binary per layer, mirroring src/.
add_executable(core_tests core/stats_test.cpp)
target_link_libraries(core_tests PRIVATE porca_core GTest::gtest_main porca_flags)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

add_executable(models_tests
  models/agent_grid_test.cpp
  models/agent_kd_tree_test.cpp
  models/linear_program_test.cpp
  models/obstacle_set_test.cpp
  models/orca_test.cpp
  models/patience_test.cpp
  models/porca_test.cpp
  models/rounding_test.cpp
  models/social_force_test.cpp
  models/swept_contact_test.cpp
  models/velocity_obstacle_test.cpp)
target_link_libraries(models_tests PRIVATE porca_models GTest::gtest_main porca_flags)
target_compile_definitions(models_tests PRIVATE
  PORCA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
gtest_discover_tests(models_tests DISCOVERY_TIMEOUT 60)

add_executable(sim_tests sim/world_test.cpp sim/scenario_test.cpp sim/path_test.cpp sim/files_test.cpp sim/measures_test.cpp
  sim/field_table_test.cpp
  sim/model_spec_test.cpp)
# The world's tests use the world alone: no planner library (scripted planners in sim_test_util.h).
target_link_libraries(sim_tests PRIVATE porca_sim GTest::gtest_main OpenMP::OpenMP_CXX porca_flags)
target_include_directories(sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sim)
# Shipped scenarios are found from the source tree.
set_property(TARGET sim_tests PROPERTY WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_executable(planners_tests planners/hybrid_astar_test.cpp planners/baselines_test.cpp
  planners/driving_pomdp_test.cpp
  planners/despot_test.cpp planners/planner_fields_test.cpp planners/adaptive_test.cpp
  planners/keep_clear_test.cpp)
target_link_libraries(planners_tests PRIVATE porca_planners GTest::gtest_main porca_flags)
target_include_directories(planners_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sim)
gtest_discover_tests(planners_tests DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_executable(data_tests data/predict_test.cpp data/import_test.cpp)
target_link_libraries(data_tests PRIVATE porca_data porca_viz porca_planners GTest::gtest_main porca_flags)
target_include_directories(data_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench)
target_compile_options(data_tests PRIVATE -Wno-restrict)  # GCC bug 105329, as below
gtest_discover_tests(data_tests DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_executable(viz_tests viz/plot_test.cpp viz/replay_test.cpp)
target_link_libraries(viz_tests PRIVATE porca_viz GTest::gtest_main porca_flags)
target_include_directories(viz_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench)
target_compile_options(viz_tests PRIVATE -Wno-restrict)
gtest_discover_tests(viz_tests DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_executable(bench_tests bench/summary_test.cpp bench/regression_test.cpp bench/sweep_test.cpp bench/field_docs_test.cpp
  bench/belief_eval_test.cpp bench/planner_bench_test.cpp)
target_link_libraries(bench_tests PRIVATE porca_bench GTest::gtest_main porca_flags)
# GCC 12's -Wrestrict false positive on inlined std::string appends (GCC bug 105329).
target_compile_options(bench_tests PRIVATE -Wno-restrict)
gtest_discover_tests(bench_tests DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_executable(cli_tests cli/crowd_cli_test.cpp cli/run_cli_test.cpp cli/bench_cli_test.cpp
  cli/hostile_input_test.cpp cli/storage_input_test.cpp
  cli/cli_test_util.cpp)
target_link_libraries(cli_tests PRIVATE porca_planners GTest::gtest_main porca_flags)
target_compile_definitions(cli_tests PRIVATE
  PORCA_BIN="$<TARGET_FILE:porca>"
  PORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PORCA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
add_dependencies(cli_tests porca)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

# The layering rule (apps > bench > planners > sim > models): no include back edge.
add_test(NAME Layering.NoIncludeBackEdges
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})

# The robustness page's judge of the adaptive planner's targets, on made-up runs (Python, no deps).
add_test(NAME Scripts.MakeRobustnessJudgesTheAdaptiveTargets
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/make_robustness_test.py)
# The tools that read runs and traces (same_trials.py --shared, trace_timeline.py), on made-up ones.
add_test(NAME Scripts.TraceToolsReadWhatTheyAreGiven
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/trace_tools_test.py)
# The fast configuration's judge (docs/PROTOCOL_FAST.md), on made-up runs (Python, no deps).
add_test(NAME Scripts.MakeFastJudgesTheFastConfiguration
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/make_fast_test.py)

# The world's contact counter against an independent replay of its traces (Python, no deps).
add_test(NAME TraceReplay.ContactsAgreeWithAnIndependentReplay
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/trace_replay_test.sh $<TARGET_FILE:porca>)

# porca bench under mpirun and as shards joined by porca merge: the same as one process.
add_test(NAME Distributed.MpiAndShardsEqualOneProcess
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/distributed_test.sh $<TARGET_FILE:porca>)

# porca replay in headless chromium: the vehicle and a pedestrian drawn where the trace says
# (pixel colours), the collision lists equal to the traces'. Skips when chromium is missing. Not in
# the asan test preset (CMakePresets.json): the page code is ASan-tested by replay_test.cpp, and
# the browser costs CI time.
add_test(NAME Replay.BrowserDrawsTheTrace
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/viz/replay_browser_test.py $<TARGET_FILE:porca>)
set_tests_properties(Replay.BrowserDrawsTheTrace PROPERTIES TIMEOUT 600)
# porca replay --video (headless chromium, ffmpeg): frame count, and the vehicle moving as the trace
# says. Release only too.
add_test(NAME Replay.VideoHasAFramePerStepAndMovesAsTheTrace
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/viz/replay_video_test.py $<TARGET_FILE:porca>)
set_tests_properties(Replay.VideoHasAFramePerStepAndMovesAsTheTrace PROPERTIES TIMEOUT 600)

# The committed Table II is what the code does (docs/PROTOCOL.md, section 8): its manifest names the
# protocol now in force, and the cheapest two trials of every row rerun to the same lines. Release
# only (the asan test preset excludes it): it reruns POMDP trials at full budget.
add_test(NAME Results.TheHeadlineTableIsWhatTheCodeDoes
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_headline.py $<TARGET_FILE:porca>
                 ${PROJECT_SOURCE_DIR}/results/table2 --source ${PROJECT_SOURCE_DIR})
set_tests_properties(Results.TheHeadlineTableIsWhatTheCodeDoes PROPERTIES TIMEOUT 600)
# The same for the fast configuration's run (docs/PROTOCOL_FAST.md, docs/FAST.md).
add_test(NAME Results.TheFastConfigurationIsWhatTheCodeDoes
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_headline.py $<TARGET_FILE:porca>
                 ${PROJECT_SOURCE_DIR}/results/fast/rollout_1m --source ${PROJECT_SOURCE_DIR})
set_tests_properties(Results.TheFastConfigurationIsWhatTheCodeDoes PROPERTIES TIMEOUT 300)

# A contributor's proof (CONTRIBUTING.md): a toy planner, a toy crowd model and a toy metric, each
# one file entered in one list (tests/extensions/list.cpp), linked into the CLI of the test build
# only (porca_toys), and run through bench, run, plot and list end to end.
add_executable(porca_toys extensions/toy_planner.cpp extensions/toy_model.cpp extensions/toy_metric.cpp
  extensions/list.cpp)
target_link_libraries(porca_toys PRIVATE porca_cli porca_flags)
add_executable(extensions_tests extensions/extensions_test.cpp cli/cli_test_util.cpp)
target_link_libraries(extensions_tests PRIVATE GTest::gtest_main porca_flags)
target_include_directories(extensions_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_compile_definitions(extensions_tests PRIVATE
  PORCA_BIN="$<TARGET_FILE:porca_toys>"
  PORCA_PLAIN_BIN="$<TARGET_FILE:porca>"
  PORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(extensions_tests porca_toys porca)
gtest_discover_tests(extensions_tests DISCOVERY_TIMEOUT 60)

add_executable(examples_tests examples/rocksample_test.cpp)
target_link_libraries(examples_tests PRIVATE porca_rocksample GTest::gtest_main porca_flags)
gtest_discover_tests(examples_tests DISCOVERY_TIMEOUT 60)

# cmake --install and find_package(porca) from an outside project (tests/install/).
add_test(NAME Install.AnOutsideProjectFindsAndLinksPorca
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Install.AnOutsideProjectFindsAndLinksPorca PROPERTIES TIMEOUT 600)

# The Python module (python/, docs/PYTHON.md): pytest, one CTest entry per file so that they run
# in parallel, against this build's module and binary.
if(PORCA_PYTHON)
  set(PORCA_PY_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PORCA_BIN=$<TARGET_FILE:porca>;PORCA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(PORCA_SANITIZE)
    # Debian's Python is not built with the sanitizers: their runtimes are preloaded so that the
    # module's ASan + UBSan code can load; Python's own allocations at exit are not our leaks.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_rt OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan_rt OUTPUT_STRIP_TRAILING_WHITESPACE)
    string(APPEND PORCA_PY_ENV ";LD_PRELOAD=${asan_rt}:${ubsan_rt};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;PORCA_SANITIZED=1")
  endif()
  file(GLOB PORCA_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(t ${PORCA_PY_TESTS})
    get_filename_component(stem ${t} NAME_WE)
    add_test(NAME Python.${stem}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(Python.${stem} PROPERTIES TIMEOUT 900 ENVIRONMENT "${PORCA_PY_ENV}")
  endforeach()
endif()

# scripts/fetch-data.sh on local copies: checksums refuse an altered file, the layout is kept, the
# committed manifest is well formed (and true of a real copy when PORCA_DATA_DIR names one).
add_test(NAME Data.FetchDataChecksEveryFileAgainstItsChecksum
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/data/fetch_data_test.sh ${PROJECT_SOURCE_DIR})
