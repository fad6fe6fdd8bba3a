#!/usr/bin/env python3
"""Checks that a committed headline result is what the code does now (docs/PROTOCOL.md, section 8).

    scripts/check_headline.py PORCA_BINARY RESULT_DIR [--per-row N] [--source DIR]

1. The result's manifest names the protocol in force: docs/PROTOCOL.md is now what it was at the
   manifest's protocol.commit (not compared, with a note, when a shallow clone lacks that commit).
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
# What a bench line adds to a trial's own line: its index and Const-Speed's matched speed (the
# rerun is given that speed).
BENCH_ONLY = {"trial", "const_speed"}


def git(source, *args):
    return subprocess.run(["git", "-C", source, *args], capture_output=True, text=True)


def protocol_unchanged(source, recorded):
    """True when docs/PROTOCOL.md is now what it was at `recorded`; None when this clone does not
    hold that commit (a shallow clone), so that it cannot tell."""
    if not recorded or git(source, "cat-file", "-e", f"{recorded}^{{commit}}").returncode != 0:
        return None
    return git(source, "diff", "--quiet", recorded, "--", "docs/PROTOCOL.md").returncode == 0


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
    recorded = manifest.get("protocol", {}).get("commit")
    if not recorded or recorded == "none" or recorded.endswith("-dirty"):
        print(f"check_headline: {a.result} names no committed protocol ({recorded!r}): rerun it under "
              f"docs/PROTOCOL.md", file=sys.stderr)
        return 1
    same = protocol_unchanged(a.source, recorded)
    if same is False:
        print(f"check_headline: {a.result} was made under docs/PROTOCOL.md as of {recorded}, and the file has "
              f"changed since: rerun it under the current protocol", file=sys.stderr)
        return 1
    if same is None:
        print(f"check_headline: commit {recorded} is not in this clone's history (shallow?): the protocol's "
              f"text is not compared; the trials are", file=sys.stderr)
    trials = [json.loads(line) for line in open(os.path.join(a.result, "trials.jsonl"))]
    checked = 0
    for t in sample(trials, a.per_row):
        now = rerun(a.porca, a.source, manifest, t)
        for k, v in t.items():
            if k in TIMING or k in BENCH_ONLY:
                continue
            if now.get(k) != v:
                print(f"check_headline: {t['scenario']} {t['planner']} trial {t['trial']}: {k} is {now.get(k)!r} "
                      f"now, {v!r} in {a.result}: the code no longer does what the committed result says",
                      file=sys.stderr)
                return 1
        checked += 1
    print(f"check_headline: {checked} trials of {a.result} reproduce exactly (protocol {recorded})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
