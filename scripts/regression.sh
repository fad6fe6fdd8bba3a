#!/usr/bin/env bash
# CI's regression check: a reduced benchmark (every scenario and planner, 10 trials each, the
# committed seed) compared with the thresholds in results/regression.json. A regression fails
# with a message naming the scenario/planner row. Needs a Release build.
set -euo pipefail
cd "$(dirname "$0")/.."
porca=build/release/apps/porca
out=build/regression
rm -rf "$out"
"$porca" bench --trials 10 --seed 1 --out "$out" --quiet
"$porca" check-regression "$out/summary.json" results/regression.json
