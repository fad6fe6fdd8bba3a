#!/usr/bin/env bash
# The robustness benchmark (docs/ROBUSTNESS.md): every planner against crowds that are not the
# planner's model, and on recorded crowds with their human driver's time to beat.
#   scripts/robustness.sh DATA [PORCA]
# DATA: the trajectories directory holding dut/*_traj_ped_filtered.csv and
# citr/*/*_traj_ped_filtered.csv (the VCI data sets, docs/IMPORT.md says where to get them).
# Everything runs with --resume into runs/robustness/: an interrupted run continues. At the end
# scripts/make_robustness.py writes results/robustness/ and the tables of docs/ROBUSTNESS.md.
# ROBUSTNESS_PLANNERS (default: paper, the five) and ROBUSTNESS_TAG (a prefix of every run
# directory, default none) run other planners into their own directories beside these:
# scripts/robustness_adaptive.sh is the adaptive planner's run (docs/PROTOCOL_ADAPTIVE.md).
set -euo pipefail
resume() { [ -f "$1/manifest.json" ] && echo --resume || true; }  # continue a started run
data=${1:?usage: scripts/robustness.sh DATA_DIR [PORCA_BINARY]}
porca=${2:-build/release/apps/porca}
runs=runs/robustness
trials=${ROBUSTNESS_TRIALS:-300}  # docs/PROTOCOL.md, section 7
planners=${ROBUSTNESS_PLANNERS:-paper}
tag=${ROBUSTNESS_TAG:-}

# 1. The three scenarios with the world's crowd swapped (the planners' models stay as they are),
# the matched-model control (POMDP-PORCA told the world's model), and the social force crowd in
# a 1/9 s world (three physics steps per planner period), so that its stiffer forces are not an
# artefact of the 1/3 s step. ROBUSTNESS_CLIPS_ONLY=1 skips this part.
if [ -z "${ROBUSTNESS_CLIPS_ONLY:-}" ]; then
  # The oracle (POMDP-PORCA told the world's model) is POMDP-PORCA's: once, with the paper's
  # planners, before the other worlds, since the adaptive planner's targets are measured against it.
  out=$runs/${tag}porca
  "$porca" bench --trials "$trials" --planners "$planners" --set crowd.model=porca --out "$out" $(resume "$out")
  if [ -z "$tag" ]; then
    for model in orca social-force; do
      "$porca" bench --trials "$trials" --set crowd.model="$model" --planners pomdp-porca \
        --param pomdp-porca.motion_model="$model" --out "$runs/matched_$model" $(resume "$runs/matched_$model")
    done
  fi
  for model in orca social-force; do
    out=$runs/$tag$model
    "$porca" bench --trials "$trials" --planners "$planners" --set crowd.model="$model" --out "$out" $(resume "$out")
  done
  out=$runs/${tag}social-force_substeps3
  "$porca" bench --trials "$trials" --planners "$planners" --set crowd.model=social-force \
    --set simulation.substeps=3 --out "$out" $(resume "$out")
fi

# 2. Every DUT and CITR clip, replayed and reactive (social force, then PORCA).
import_all() {  # CROWD MODEL DIR
  mkdir -p "$3"
  for f in "$data"/dut/*_traj_ped_filtered.csv "$data"/citr/*/*_traj_ped_filtered.csv; do
    local set=citr
    case "$f" in "$data"/dut/*) set=dut ;; esac
    local out="$3/${set}_$(basename "$f" _traj_ped_filtered.csv).json"
    [ -f "$out" ] || "$porca" import --data "$f" --format vci --crowd "$1" --model "$2" \
                       --name "$(basename "$out" .json)" --out "$out"
  done
}
bench_clips() {  # DIR SET TRIALS OUT
  local list
  list=$(ls "$1"/"$2"_*.json | paste -sd, -)
  "$porca" bench --scenarios "$list" --planners "$planners" --trials "$3" --out "$4" $(resume "$4")
}
import_all replay porca "$runs/clips/replay"
import_all reactive social-force "$runs/clips/reactive-social-force"
import_all reactive porca "$runs/clips/reactive-porca"
# Replay is deterministic: one trial per clip (its planner seed). Reactive crowds are random:
# enough trials per clip that each data set has >= 100 per planner (17 DUT, 26 CITR clips).
bench_clips "$runs/clips/replay" dut 1 "$runs/${tag}replay_dut"
bench_clips "$runs/clips/replay" citr 1 "$runs/${tag}replay_citr"
for crowd in reactive-social-force reactive-porca; do
  bench_clips "$runs/clips/$crowd" dut 6 "$runs/${tag}${crowd}_dut"
  bench_clips "$runs/clips/$crowd" citr 4 "$runs/${tag}${crowd}_citr"
done

[ -n "${ROBUSTNESS_CLIPS_ONLY:-}" ] || python3 scripts/make_robustness.py "$runs" results/robustness \
  scripts/robustness_notes.md docs/ROBUSTNESS.md
