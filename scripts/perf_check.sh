#!/usr/bin/env bash
# CI's speed check: POMDP-PORCA's decisions on recorded plaza situations (porca planner-bench),
# divided by a fixed reference workload timed in the same process, against the ratio stored in
# results/perf_baseline.json. It fails when decisions got slower than the stored ratio times its
# tolerance: a ratio, not an absolute time, so a slower CI machine does not fail for itself.
# Needs a Release build. Usage: scripts/perf_check.sh [--update]   (--update stores the ratio)
set -euo pipefail
cd "$(dirname "$0")/.."
porca=build/release/apps/porca
baseline=results/perf_baseline.json
out=$(OMP_NUM_THREADS=1 "$porca" planner-bench --scenario plaza_150 --planner pomdp-porca --seeds 1 --decisions 30 --repeats 2)
ratio=$(python3 -c "import json,sys; print(json.loads(sys.argv[1])['ratio_to_reference'])" "$out")
median=$(python3 -c "import json,sys; print(json.loads(sys.argv[1])['ms']['median'])" "$out")
if [ "${1:-}" = "--update" ]; then
  python3 - "$out" "$baseline" <<'PY'
import json, sys
r = json.loads(sys.argv[1])
json.dump({"ratio_to_reference": r["ratio_to_reference"], "tolerance": 1.5,
           "decision_ms_median": r["ms"]["median"], "reference_ms": r["reference_ms"],
           "workload": "planner-bench --scenario plaza_150 --planner pomdp-porca --seeds 1 --decisions 30 --repeats 2"},
          open(sys.argv[2], "w"), indent=2)
PY
  echo "perf_check: stored ratio $ratio (decision median $median ms) in $baseline"
  exit 0
fi
python3 - "$ratio" "$median" "$baseline" <<'PY'
import json, sys
ratio, median, b = float(sys.argv[1]), float(sys.argv[2]), json.load(open(sys.argv[3]))
limit = b["ratio_to_reference"] * b["tolerance"]
print(f"perf_check: decisions / reference = {ratio:.3f} (median {median:.1f} ms); stored {b['ratio_to_reference']:.3f}, limit {limit:.3f}")
if ratio > limit:
    print("perf_check: FAILED: decisions got slower than the stored ratio allows", file=sys.stderr)
    sys.exit(1)
PY
