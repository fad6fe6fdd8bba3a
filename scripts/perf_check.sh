#!/usr/bin/env bash
# CI's speed check: POMDP-PORCA's decisions on recorded plaza situations (porca planner-bench,
# exact rollouts) and the crowd step (porca crowd-bench: PORCA, the reference library's Circle,
# N = 1000, one thread), each divided by a fixed reference workload timed in the same process,
# against the ratios stored in results/perf_baseline.json. It fails when either got slower than
# its stored ratio times the tolerance: a ratio, not an absolute time, so a slower CI machine
# does not fail for itself.
# Needs a Release build. Usage: scripts/perf_check.sh [--update]   (--update stores the ratio)
set -euo pipefail
cd "$(dirname "$0")/.."
porca=build/release/apps/porca
baseline=results/perf_baseline.json
decisions="planner-bench --scenario plaza_150 --planner pomdp-porca --seeds 1 --decisions 30 --repeats 2"
crowd="crowd-bench --model porca --n 1000 --steps 200 --repeats 3"
# shellcheck disable=SC2086  # the workloads are words
out=$(OMP_NUM_THREADS=1 "$porca" $decisions)
# shellcheck disable=SC2086
crowd_out=$(OMP_NUM_THREADS=1 "$porca" $crowd)
if [ "${1:-}" = "--update" ]; then
  python3 - "$out" "$crowd_out" "$baseline" "$decisions" "$crowd" <<'PY'
import json, sys
r, c = json.loads(sys.argv[1]), json.loads(sys.argv[2])
json.dump({"ratio_to_reference": r["ratio_to_reference"], "tolerance": 1.5,
           "decision_ms_median": r["ms"]["median"], "reference_ms": r["reference_ms"], "workload": sys.argv[4],
           "crowd_step": {"ratio_to_reference": c["ratio_to_reference"], "ns_per_agent_step": c["ns_per_agent_step"],
                          "reference_ms": c["reference_ms"], "workload": sys.argv[5]}},
          open(sys.argv[3], "w"), indent=2)
print(f"perf_check: stored decision ratio {r['ratio_to_reference']:.3f} (median {r['ms']['median']:.1f} ms) and "
      f"crowd-step ratio {c['ratio_to_reference']:.3f} ({c['ns_per_agent_step']:.0f} ns per agent-step) in {sys.argv[3]}")
PY
  exit 0
fi
python3 - "$out" "$crowd_out" "$baseline" <<'PY'
import json, sys
r, c, b = json.loads(sys.argv[1]), json.loads(sys.argv[2]), json.load(open(sys.argv[3]))
failed = False
for what, ratio, stored, shown in [
        ("decisions", r["ratio_to_reference"], b["ratio_to_reference"], f"median {r['ms']['median']:.1f} ms"),
        ("crowd step", c["ratio_to_reference"], b["crowd_step"]["ratio_to_reference"],
         f"{c['ns_per_agent_step']:.0f} ns per agent-step")]:
    limit = stored * b["tolerance"]
    print(f"perf_check: {what} / reference = {ratio:.3f} ({shown}); stored {stored:.3f}, limit {limit:.3f}")
    if ratio > limit:
        print(f"perf_check: FAILED: the {what} got slower than the stored ratio allows", file=sys.stderr)
        failed = True
sys.exit(1 if failed else 0)
PY
