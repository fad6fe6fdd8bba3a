#!/usr/bin/env python3
"""The recorded human drivers' comfort, per clip set (docs/ROBUSTNESS.md, "The human drivers"):
every CITR and DUT clip imported (replayed crowd), one trial each so that the trial record carries
the recorded drive's measures (human_accel_rms, human_jerk_rms, human_travel_time_s), aggregated
per set. The measures do not depend on the planner; Const-Speed's are shown beside them.

    scripts/human_comfort.py DATA [PORCA] [--out results/human_comfort.json]
DATA: the trajectories directory (scripts/fetch-data.sh DATA)."""
import argparse
import glob
import json
import os
import statistics
import subprocess
import sys
import tempfile


def main():
    p = argparse.ArgumentParser()
    p.add_argument("data")
    p.add_argument("porca", nargs="?", default="build/release/apps/porca")
    p.add_argument("--out", default="results/human_comfort.json")
    a = p.parse_args()
    sets = {"dut": sorted(glob.glob(os.path.join(a.data, "dut", "*_traj_ped_filtered.csv"))),
            "citr": sorted(glob.glob(os.path.join(a.data, "citr", "*", "*_traj_ped_filtered.csv")))}
    rows, clips = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, files in sets.items():
            records = []
            for f in files:
                scenario = os.path.join(tmp, os.path.basename(f) + ".json")
                subprocess.run([a.porca, "import", "--data", f, "--format", "vci", "--dataset", name, "--crowd",
                                "replay", "--out", scenario], check=True, capture_output=True)
                out = subprocess.run([a.porca, "run", "--scenario", scenario, "--planner", "const-speed", "--seed", "1"],
                                     check=True, capture_output=True, text=True).stdout
                r = json.loads(out)
                records.append(r)
                clips.setdefault(name, []).append({k: r.get(k) for k in (
                    "scenario", "human_travel_time_s", "human_accel_rms", "human_jerk_rms", "accel_rms", "jerk_rms")})
            if not records:
                sys.exit(f"human_comfort: no {name} clips under {a.data}")
            def stat(key):
                v = [r[key] for r in records if r.get(key) is not None]
                return {"median": statistics.median(v), "mean": statistics.fmean(v), "n": len(v)}
            rows.append({"set": name, "clips": len(records), "human_accel_rms": stat("human_accel_rms"),
                         "human_jerk_rms": stat("human_jerk_rms"), "const_speed_accel_rms": stat("accel_rms"),
                         "const_speed_jerk_rms": stat("jerk_rms")})
    result = {"rows": rows, "clips": clips, "command": "scripts/human_comfort.py DATA " + a.porca}
    tmp_out = a.out + ".tmp"
    with open(tmp_out, "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")
    os.replace(tmp_out, a.out)
    print("| set | clips | human accel RMS, m/s^2: median (mean) | human jerk RMS, m/s^3: median (mean) | "
          "Const-Speed accel RMS | Const-Speed jerk RMS |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        m = lambda k: f"{r[k]['median']:.3f} ({r[k]['mean']:.3f})"
        print(f"| {r['set'].upper()} | {r['clips']} | {m('human_accel_rms')} | {m('human_jerk_rms')} | "
              f"{m('const_speed_accel_rms')} | {m('const_speed_jerk_rms')} |")


if __name__ == "__main__":
    main()
