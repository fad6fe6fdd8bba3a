#!/usr/bin/env python3
"""Checks that a committed headline result is what the code does now (docs/PROTOCOL.md, section 8).

    scripts/check_headline.py PORCA_BINARY RESULT_DIR [--per-row N] [--source DIR]

1. The result's manifest names the protocol in force: its protocol.commit is the commit that
   last changed docs/PROTOCOL.md in the source tree.
2. A sample of its trials, rerun one by one with `porca run --bench-trial K`, gives the committed
   lines field for field (timing aside): per scenario and planner the N trials (default 2) that
   cost least wall time, so that the check stays cheap and still touches every row. Const-Speed
   reruns at the speed the manifest recorded (POMDP-PORCA's mean over the whole run).

Exit 1 naming the first trial or field that differs; 0 when every sampled trial is equal.
"""
import argparse
import json
import os
import subprocess
import sys

TIMING = {"planning_ms", "wall_time_s", "realtime_factor", "timeouts"}


def protocol_commit(source):
    out = subprocess.run(["git", "-C", source, "log", "-1", "--format=%h", "--", "docs/PROTOCOL.md"],
                         capture_output=True, text=True)
    return out.stdout.strip() if out.returncode == 0 else ""


def sample(trials, per_row):
    rows = {}
    for t in trials:
        rows.setdefault((t["scenario"], t["planner"]), []).append(t)
    picked = []
    for key in sorted(rows):
        picked += sorted(rows[key], key=lambda t: (t["wall_time_s"], t["trial"]))[:per_row]
    return picked


def rerun(porca, source, manifest, trial):
    config = manifest["config"]
    scenario = next(s for s in config["scenarios"] if s["name"] == trial["scenario"])
    cmd = [porca, "run", "--scenario", os.path.join(source, scenario["file"]), "--planner", trial["planner"],
           "--bench-trial", str(trial["trial"]), "--base-seed", str(config["seed"])]
    for name, value in sorted(config.get("params", {}).items()):
        cmd += ["--param", f"{name}={value}"]
    for item in config.get("set", []):
        cmd += ["--set", item]
    if trial["planner"] == "const-speed" and trial["scenario"] in manifest.get("const_speed_speeds", {}):
        cmd += ["--speed", repr(manifest["const_speed_speeds"][trial["scenario"]])]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"check_headline: {' '.join(cmd)} failed ({out.returncode}): {out.stderr.strip()}")
    return json.loads(out.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("porca")
    ap.add_argument("result")
    ap.add_argument("--per-row", type=int, default=2)
    ap.add_argument("--source", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    a = ap.parse_args()
    manifest = json.load(open(os.path.join(a.result, "manifest.json")))
    current = protocol_commit(a.source)
    recorded = manifest.get("protocol", {}).get("commit")
    if not current:
        sys.exit("check_headline: no git history of docs/PROTOCOL.md in " + a.source)
    if recorded != current:
        print(f"check_headline: {a.result} was made under protocol {recorded}, but docs/PROTOCOL.md is now "
              f"at {current}: rerun it under the current protocol", file=sys.stderr)
        return 1
    trials = [json.loads(line) for line in open(os.path.join(a.result, "trials.jsonl"))]
    checked = 0
    for t in sample(trials, a.per_row):
        now = rerun(a.porca, a.source, manifest, t)
        for k, v in t.items():
            if k in TIMING or k == "trial":
                continue
            if now.get(k) != v:
                print(f"check_headline: {t['scenario']} {t['planner']} trial {t['trial']}: {k} is {now.get(k)!r} "
                      f"now, {v!r} in {a.result}: the code no longer does what the committed result says",
                      file=sys.stderr)
                return 1
        checked += 1
    print(f"check_headline: {checked} trials of {a.result} reproduce exactly (protocol {current})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
