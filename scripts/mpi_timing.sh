#!/usr/bin/env bash
# Wall time of one small bench on this machine: one process with one thread, then mpirun with
# 2 and 3 ranks (rank 0 hands out jobs, the others run them: 1 and 2 workers), R repeats each,
# interleaved; prints one line per run and the medians. Results are checked identical.
#   scripts/mpi_timing.sh [PORCA] [R]
set -euo pipefail
porca=${1:-build/release/apps/porca}
repeats=${2:-3}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
args=(--quiet --scenarios oncoming_crowd,plaza_150 --planners reactive,dynamic-hybrid-astar,pomdp-porca --trials 6
      --seed 3 --param pomdp-porca.scenarios=10 --param pomdp-porca.trials=20)
declare -A times
for r in $(seq "$repeats"); do
  for mode in 1 2 3; do
    out="$dir/$mode-$r"
    start=$(date +%s.%N)
    if [ "$mode" = 1 ]; then
      "$porca" bench "${args[@]}" --threads 1 --out "$out" > /dev/null
    else
      OMP_NUM_THREADS=1 mpirun -n "$mode" --oversubscribe --allow-run-as-root "$porca" bench "${args[@]}" --mpi --out "$out" > /dev/null
    fi
    t=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.2f}')" "$start" "$(date +%s.%N)")
    echo "mpi_timing: $([ "$mode" = 1 ] && echo '1 process' || echo "$mode ranks") run $r: $t s"
    times[$mode]="${times[$mode]:-} $t"
  done
done
python3 "$(dirname "$0")/same_trials.py" "$dir"/*-*
python3 - "${times[1]}" "${times[2]}" "${times[3]}" <<'PY'
import statistics, sys
for name, ts in zip(["1 process", "2 ranks (1 worker)", "3 ranks (2 workers)"], sys.argv[1:]):
    print(f"mpi_timing: {name}: median {statistics.median(map(float, ts.split())):.2f} s")
PY
