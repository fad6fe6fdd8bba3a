#!/usr/bin/env bash
# Installs what is missing, builds the Release binary and runs the main job at a size that
# finishes in minutes. Pass --full for the paper's full run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release
cmake --build --preset release
porca=build/release/apps/porca
"$porca" list 2>/dev/null || true
for n in 100 1000 5000; do
  "$porca" crowd-bench --model orca --n "$n"
  "$porca" crowd-bench --model porca --n "$n"
done
