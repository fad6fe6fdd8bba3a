#!/usr/bin/env bash
# Independent replay of traces (scripts/check_trace_contacts.py) against the world's contact
# counter, on trials that do touch people: Const-Speed through the stationary crowd and across
# the plaza. Fails if the replay disagrees, or if none of the traces holds a contact (then the
# check would prove nothing).
set -euo pipefail
porca=$1
src=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for seed in 13 28 30 41 57; do
  "$porca" run --scenario "$src/scenarios/stationary_crowd.json" --planner const-speed --speed 0.95 \
    --seed $seed --trace "$dir/s$seed.json" > /dev/null
done
"$porca" run --scenario "$src/scenarios/plaza_150.json" --planner const-speed --speed 1.0 --seed 23 \
  --trace "$dir/p23.json" > /dev/null
python3 "$src/scripts/check_trace_contacts.py" "$dir"/*.json | tee "$dir/report.txt"
python3 - "$dir" <<'PY'
import glob, json, sys
n = sum(json.load(open(f))["result"]["contacts"] for f in glob.glob(sys.argv[1] + "/*.json"))
print(f"trace_replay_test: {n} contacts in the traces")
sys.exit(0 if n > 0 else 1)
PY
