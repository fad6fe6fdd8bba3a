#!/usr/bin/env bash
# The whole test suite: dependencies, the Release build (warnings are errors) and its tests, the
# same tests under AddressSanitizer + UndefinedBehaviorSanitizer, then the benchmark regression
# check (scripts/regression.sh). This is what CI runs (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh

cmake --preset release -DPORCA_BUILD_TESTS=ON
cmake --build --preset release
ctest --preset release

cmake --preset asan -DPORCA_BUILD_TESTS=ON
cmake --build --preset asan
ctest --preset asan

scripts/regression.sh
