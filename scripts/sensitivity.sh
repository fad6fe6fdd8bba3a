#!/usr/bin/env bash
# The sensitivity runs of docs/PROTOCOL.md (section 6): each free choice varied alone against the
# protocol's defaults, 100 trials per cell (trials 0-99, paired with results/table2's), cheapest
# cells first. Every cell runs with --resume into results/sensitivity/CELL/, so an interrupted run
# continues where it stopped; then scripts/make_sensitivity.py writes docs/SENSITIVITY.md from
# whatever cells are complete (the others are listed as not run).
#   scripts/sensitivity.sh [PORCA_BINARY] [CELL ...]     (default: every cell, in order)
set -euo pipefail
cd "$(dirname "$0")/.."
porca=${1:-build/release/apps/porca}
shift || true
out=results/sensitivity
trials=${SENSITIVITY_TRIALS:-100}
both="pomdp-pref-vel,pomdp-porca"
each() { for p in pomdp-pref-vel pomdp-porca; do echo "--param $p.$1"; done; }

cell_args() {  # CELL -> the bench arguments that make it
  case "$1" in
    rollout_pref_vel) echo "--planners pomdp-porca --param pomdp-porca.rollout_model_range=0" ;;
    rollout_1m) echo "--planners pomdp-porca --param pomdp-porca.rollout_model_range=1" ;;
    gate_0.05) echo "--planners $both $(each collision_gate=0.05)" ;;
    noise_additive) echo "--set vehicle.control_noise_model=additive" ;;
    density_10 | density_30 | density_40)
      echo "--scenarios stationary_crowd --set crowd.generators.0.count=${1#density_}" ;;
    leaf_resume) echo "--planners $both $(each leaf_value=resume)" ;;
    # One core per trial (bench runs one trial per thread; the search itself keeps one thread).
    budget_0.3s) echo "--planners $both $(each trials=0) $(each time_per_move=0.3)" ;;
    *) echo "sensitivity.sh: unknown cell '$1'" >&2; return 2 ;;
  esac
}

cells=("$@")
[ ${#cells[@]} -gt 0 ] || cells=(rollout_pref_vel rollout_1m gate_0.05 noise_additive density_10 density_30
                                 density_40 leaf_resume budget_0.3s)
for cell in "${cells[@]}"; do
  args=$(cell_args "$cell")
  dir=$out/$cell
  resume=""
  [ -f "$dir/manifest.json" ] && resume=--resume
  echo "sensitivity: $cell: porca bench --trials $trials $args" >&2
  # shellcheck disable=SC2086  # the cell's arguments are words
  "$porca" bench --trials "$trials" $args --out "$dir" $resume --quiet
done
python3 scripts/make_sensitivity.py
