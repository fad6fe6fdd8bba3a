#!/usr/bin/env bash
# Which behaviour the adaptive belief (pomdp-adaptive's: PORCA, social force, oblivious, its
# priors and spread) takes recorded people for: every DUT and CITR clip replayed (people follow
# their tracks), `porca belief-eval` along a Const-Speed drive, and the classifications pooled
# per data set and horizon into results/recorded_behaviours.json (docs/PLANNERS.md reads it).
#   scripts/classify_recorded.sh DATA [PORCA_BINARY]        (from the repository root)
# DATA: the trajectories directory, as scripts/robustness.sh's.
set -euo pipefail
data=${1:?usage: scripts/classify_recorded.sh DATA_DIR [PORCA_BINARY]}
porca=${2:-build/release/apps/porca}
runs=runs/classify_recorded
mkdir -p "$runs/clips"
for f in "$data"/dut/*_traj_ped_filtered.csv "$data"/citr/*/*_traj_ped_filtered.csv; do
  set=citr
  case "$f" in "$data"/dut/*) set=dut ;; esac
  name=${set}_$(basename "$f" _traj_ped_filtered.csv)
  [ -f "$runs/clips/$name.json" ] || "$porca" import --data "$f" --format vci --crowd replay --model porca \
                                       --name "$name" --out "$runs/clips/$name.json" 2> /dev/null
  # Replay is deterministic: one trial (its seed drives only the vehicle's control noise).
  [ -f "$runs/$name.json" ] || "$porca" belief-eval --scenario "$runs/clips/$name.json" --trials 1 \
                                 --horizons 2,4,8 --out "$runs/$name.json" > /dev/null
done
python3 - "$runs" results/recorded_behaviours.json <<'PY'
import glob, json, os, sys
runs, out = sys.argv[1], sys.argv[2]
pooled = {}
for path in sorted(glob.glob(os.path.join(runs, "*.json"))):
    r = json.load(open(path))
    name = os.path.basename(path)[:-5]
    ds = name.split("_")[0]
    b = r["behaviours"]
    for h in b["horizons"]:
        cell = pooled.setdefault(ds, {}).setdefault(h["t"], {"people": 0, "clips": 0})
        of = next(iter(h["classified"].values()))["of"]
        cell["people"] += of
        cell["clips"] += 1
        for k, v in h["classified"].items():
            cell[k] = cell.get(k, 0) + v["count"]
    prior = b["prior"]
    sigma_floor = r["sigma_floor"]
result = {"what": "people of every replayed clip classified by the adaptive belief (most probable behaviour), "
                  "pooled per data set at each time since the clip's start",
          "prior": prior, "sigma_floor": sigma_floor, "data_sets": {}}
for ds, by_t in pooled.items():
    result["data_sets"][ds] = [dict(t=float(t), **{k: (v / c["people"] if k not in ("people", "clips") and c["people"] else v)
                                                  for k, v in c.items()}) for t, c in sorted(by_t.items())]
os.makedirs(os.path.dirname(out), exist_ok=True)
with open(out + ".tmp", "w") as f:
    json.dump(result, f, indent=1, sort_keys=True)
    f.write("\n")
os.replace(out + ".tmp", out)
print(json.dumps(result["data_sets"], indent=1))
PY
