#!/usr/bin/env bash
# The whole test suite: dependencies, the Release build (warnings are errors) and its tests
# (including the headless-browser replay test, Release only, and the MPI test), the decision-speed check
# (scripts/perf_check.sh), the same tests under AddressSanitizer + UndefinedBehaviorSanitizer,
# the benchmark regression check (scripts/regression.sh), then every libFuzzer target for a
# bounded time after replaying its regression cases (scripts/fuzz.sh). This is what CI runs
# (.ci/run), which must stay under 25 minutes on 2 cores: the fuzzing gets PORCA_FUZZ_SECONDS
# per target (default 20), less when the run is late (each target its share of the time left
# before the 23-minute mark, measured after the fuzz build), and is skipped, saying so, when fewer
# than 8 minutes remain at its start (scripts/fuzz.sh all 60 is the longer local run).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh

cmake --preset release -DPORCA_BUILD_TESTS=ON
cmake --build --preset release
ctest --preset release
scripts/perf_check.sh

cmake --preset asan -DPORCA_BUILD_TESTS=ON
cmake --build --preset asan
ctest --preset asan

scripts/regression.sh

# The whole run must end 2 minutes inside CI's 25 (the clone and the runner's start-up take the rest).
deadline=$(( $(date +%s) - SECONDS + 23 * 60 ))
if [ $((deadline - $(date +%s))) -lt $((8 * 60)) ]; then
  echo "test.sh: fuzzing skipped: ${SECONDS} s used of the 23-minute budget (run scripts/fuzz.sh all 60)"
  exit 0
fi
PORCA_FUZZ_DEADLINE=$deadline scripts/fuzz.sh all "${PORCA_FUZZ_SECONDS:-20}"
echo "test.sh: done in ${SECONDS} s"
