#!/usr/bin/env bash
# The benchmark beyond one process: `mpirun -n 3` (as root: --allow-run-as-root) and three
# shards joined by `porca merge` must give, trial by trial and in the summary (timing aside),
# what one process with one thread gives. Skips (exit 0 with a message) when mpirun is missing.
set -euo pipefail
porca=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
args=(--quiet --scenarios oncoming_crowd --planners const-speed,reactive,pomdp-porca --trials 3 --seed 7
      --param pomdp-porca.scenarios=10 --param pomdp-porca.trials=10)
"$porca" bench "${args[@]}" --threads 1 --out "$dir/one" > /dev/null
for k in 1 2 3; do "$porca" bench "${args[@]}" --shard $k/3 --out "$dir/shard$k" > /dev/null; done
"$porca" merge --quiet "$dir/shard1" "$dir/shard2" "$dir/shard3" --out "$dir/merged" > /dev/null
runs=("$dir/merged")
if command -v mpirun > /dev/null; then
  # Under AddressSanitizer, leak checking is off for the MPI ranks only: OpenMPI 4.1 keeps
  # allocations in its plugins past MPI_Finalize and unloads the plugins, so LeakSanitizer
  # reports them from "<unknown module>" where no suppression can name them. The same bench
  # code runs with leak checking in the one-process and shard runs above.
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    mpirun -n 3 --oversubscribe --allow-run-as-root -x ASAN_OPTIONS \
    "$porca" bench "${args[@]}" --mpi --out "$dir/mpi" > /dev/null
  runs+=("$dir/mpi")
else
  echo "distributed_test: mpirun not installed: the MPI run is skipped (apt-get install openmpi-bin libopenmpi-dev)"
fi
python3 "$(dirname "$0")/../../scripts/same_trials.py" --summary "$dir/one" "${runs[@]}"
