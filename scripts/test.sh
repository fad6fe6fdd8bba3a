#!/usr/bin/env bash
# The whole test suite: dependencies, the Release build (warnings are errors) and its tests
# (including the headless-browser replay test, Release only, the MPI test and the install test),
# the decision-speed check (scripts/perf_check.sh), the same tests under AddressSanitizer +
# UndefinedBehaviorSanitizer, the benchmark regression check (scripts/regression.sh), then every
# libFuzzer target for PORCA_FUZZ_SECONDS each (default 20) after replaying its regression cases
# (scripts/fuzz.sh). This is what CI runs (.ci/run), inside its 25 minutes on 2 cores: each phase
# prints when it ends, and the fuzzing, last, shares what is left before the 24-minute mark
# (PORCA_FUZZ_DEADLINE, seconds since the epoch; a target with under 5 s left is skipped, saying
# so), at most PORCA_FUZZ_SECONDS per target. scripts/fuzz.sh all 60 is the longer local run.
set -euo pipefail
cd "$(dirname "$0")/.."
phase() { echo "test.sh: $1 done at ${SECONDS} s"; }
scripts/install-deps.sh

cmake --preset release -DPORCA_BUILD_TESTS=ON
cmake --build --preset release
phase "release build"
ctest --preset release
phase "release tests"
scripts/perf_check.sh
phase "speed check"

cmake --preset asan -DPORCA_BUILD_TESTS=ON
cmake --build --preset asan
phase "sanitizer build"
ctest --preset asan
phase "sanitizer tests"

scripts/regression.sh
phase "regression check"

PORCA_FUZZ_DEADLINE=${PORCA_FUZZ_DEADLINE:-$(( $(date +%s) - SECONDS + 24 * 60 ))} \
  scripts/fuzz.sh all "${PORCA_FUZZ_SECONDS:-20}"
echo "test.sh: done in ${SECONDS} s"
