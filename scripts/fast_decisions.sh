#!/usr/bin/env bash
# The decision-time rounds of docs/PROTOCOL_FAST.md (rule 3): POMDP-PORCA's plaza decisions on one
# core, exact rollouts and the fast configuration (rollout_model_range=1) interleaved, ROUNDS times
# (default 3). One JSON line per (round, configuration) goes to OUT (default
# results/fast/decisions.jsonl, replaced only when every round has finished). Run it on an
# otherwise idle machine: the figures are wall-clock times.
#   scripts/fast_decisions.sh [PORCA_BINARY] [OUT]
set -euo pipefail
porca=${1:-build/release/apps/porca}
out=${2:-results/fast/decisions.jsonl}
rounds=${ROUNDS:-3}
tmp=$(mktemp "$out.XXXXXX")
trap 'rm -f "$tmp"' EXIT
for round in $(seq 1 "$rounds"); do
  for config in exact fast; do
    range=inf
    [ "$config" = fast ] && range=1
    line=$(OMP_NUM_THREADS=1 taskset -c 1 "$porca" planner-bench --scenario plaza_150 --planner pomdp-porca \
             --seeds 1-3 --decisions 40 --param pomdp-porca.rollout_model_range=$range)
    python3 -c 'import json, sys; d = json.loads(sys.argv[3]); d["round"] = int(sys.argv[1]); d["configuration"] = sys.argv[2]; print(json.dumps(d))' \
      "$round" "$config" "$line" >> "$tmp"
    echo "fast_decisions: round $round, $config: $(python3 -c 'import json, sys; m = json.loads(sys.argv[1])["ms"]; print("median %.1f ms, p99 %.1f ms" % (m["median"], m["p99"]))' "$line")" >&2
  done
done
mv "$tmp" "$out"
trap - EXIT
