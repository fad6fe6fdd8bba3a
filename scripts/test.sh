#!/usr/bin/env bash
# The whole test suite: dependencies, the Release build (warnings are errors) and its tests
# (including the headless-browser replay test, Release only, and the MPI test), the decision-speed check
# (scripts/perf_check.sh), the same tests under AddressSanitizer + UndefinedBehaviorSanitizer,
# the benchmark regression check (scripts/regression.sh), then every libFuzzer target for a
# bounded time after replaying its regression cases (scripts/fuzz.sh). This is what CI runs
# (.ci/run), which must stay under 25 minutes on 2 cores: the fuzzing gets PORCA_FUZZ_SECONDS
# per target (default 20), less when the run is already late, and is skipped, saying so, when
# fewer than 8 minutes of that budget remain (scripts/fuzz.sh all 60 is the longer local run).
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

budget=$((25 * 60 - 90 - SECONDS))   # 90 s of margin
if [ "$budget" -lt $((8 * 60)) ]; then
  echo "test.sh: fuzzing skipped: ${SECONDS} s used of the 25-minute CI budget (run scripts/fuzz.sh all 60)"
  exit 0
fi
per_target=$(( (budget - 5 * 60) / 6 ))   # about 5 minutes to build the fuzz targets
[ "$per_target" -le "${PORCA_FUZZ_SECONDS:-20}" ] || per_target=${PORCA_FUZZ_SECONDS:-20}
[ "$per_target" -ge 5 ] || per_target=5
scripts/fuzz.sh all "$per_target"
