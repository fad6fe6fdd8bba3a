#!/usr/bin/env bash
# ThreadSanitizer run (the tsan preset: clang, libomp with the Archer tool so that OpenMP's own
# synchronisation is understood): a small bench with 2 threads across trials and 2 threads
# inside each POMDP-PORCA search, under TSan (any report fails: halt_on_error; reports from the uninstrumented OpenMP runtime itself are ignored, as
# Archer asks), then the same
# bench with 1 thread everywhere, and the two compared trial by trial (timing fields aside): the
# results are claimed identical at any thread count.
#   scripts/tsan.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset tsan -DPORCA_BUILD_TESTS=OFF > /dev/null
cmake --build --preset tsan --target porca
porca=build/tsan/apps/porca
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ignore_noninstrumented_modules=1"
export OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so ARCHER_OPTIONS=verbose=0
args=(--quiet --scenarios oncoming_crowd,plaza_150 --planners const-speed,reactive,pomdp-porca --trials 3 --seed 5
      --param pomdp-porca.scenarios=10 --param pomdp-porca.trials=20)
"$porca" bench "${args[@]}" --threads 2 --param pomdp-porca.threads=2 --out "$dir/two" > /dev/null
"$porca" bench "${args[@]}" --threads 1 --param pomdp-porca.threads=1 --out "$dir/one" > /dev/null
python3 scripts/same_trials.py "$dir/one" "$dir/two"
echo "tsan: no data race reported (2 threads across trials and inside the search)"
