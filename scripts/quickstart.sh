#!/usr/bin/env bash
# Installs what is missing, builds the Release binary and runs the main job: the Table II
# benchmark, at 10 trials per scenario and planner (a few minutes on 2 cores), into runs/quick.
#   scripts/quickstart.sh            # 3 scenarios x 5 planners x 10 trials
#   scripts/quickstart.sh --full     # the paper's run: 300 trials each (about an hour on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release -DPORCA_BUILD_TESTS=OFF
cmake --build --preset release
porca=build/release/apps/porca
"$porca" list
if [ "${1:-}" = "--full" ]; then
  out=runs/full-$(date +%Y%m%d-%H%M%S)
  "$porca" bench --out "$out"
else
  out=runs/quick-$(date +%Y%m%d-%H%M%S)
  "$porca" bench --trials 10 --out "$out"
fi
"$porca" plot "$out"
echo "quickstart: results in $out (summary.json, summary.csv, trials.jsonl, plots/)"
