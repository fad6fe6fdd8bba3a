#!/usr/bin/env python3
"""Checks a benchmark's contact counts against independent replays of its traces.

From BENCH_DIR/trials.jsonl it takes every trial that counted a contact, then every near miss
(min_clearance_m below --near, default 0.05 m: where a missed overlap would hide), together at
most --max-per-row per scenario and planner (contacts first), and --sample
more trials per scenario and planner (seeded choice), re-runs each with `porca run --trace`
(the trial's seed, and Const-Speed's recorded speed), checks that the re-run reproduces the
trial's line (contacts, collisions, min_clearance_m), and re-plays the trace with
scripts/check_trace_contacts.py. Writes BENCH_DIR/contact_check.json and prints a summary.

    scripts/verify_contacts.py BENCH_DIR [--porca build/release/apps/porca] [--sample 3]
        [--near 0.05] [--max-per-row 40] [--jobs 2]
"""
import argparse
import json
import os
import random
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_trace_contacts  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bench_dir")
    ap.add_argument("--porca", default="build/release/apps/porca")
    ap.add_argument("--sample", type=int, default=3)
    ap.add_argument("--near", type=float, default=0.05)
    ap.add_argument("--max-per-row", type=int, default=40)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()

    manifest = json.load(open(os.path.join(a.bench_dir, "manifest.json")))
    files = {s["name"]: s["file"] for s in manifest["config"]["scenarios"]}
    params = manifest["config"].get("params", {})
    rows = {}
    for line in open(os.path.join(a.bench_dir, "trials.jsonl")):
        t = json.loads(line)
        rows.setdefault((t["scenario"], t["planner"]), []).append(t)
    rng = random.Random(1)
    chosen = []
    for key in sorted(rows):
        trials = sorted(rows[key], key=lambda t: t["trial"])
        # Trials that counted a contact first, then near misses: the cap must not drop a contact.
        flagged = [t for t in trials if t["contacts"] > 0] + \
            [t for t in trials if t["contacts"] == 0 and t["min_clearance_m"] is not None and t["min_clearance_m"] < a.near]
        rest = [t for t in trials if t not in flagged]
        pick = flagged[: a.max_per_row] + rng.sample(rest, min(a.sample, len(rest)))
        chosen += [(key, t, "flagged" if t in flagged else "sample") for t in pick]

    tmp = tempfile.mkdtemp()

    def run(item):
        (scenario, planner), t, why = item
        trace = os.path.join(tmp, f"{scenario}-{planner}-{t['trial']}.json")
        cmd = [a.porca, "run", "--scenario", files[scenario], "--planner", planner, "--seed", str(t["seed"]),
               "--trace", trace]
        if planner == "const-speed" and t.get("const_speed") is not None:
            cmd += ["--speed", repr(t["const_speed"])]
        for k, v in params.items():  # `porca run` rejects a --param for another planner
            if k.startswith(planner + "."):
                cmd += ["--param", f"{k}={v}"]
        out = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        same = all(out[k] == t[k] for k in ("contacts", "collisions", "reached_goal", "travel_time_s")) and \
            out["min_clearance_m"] == t["min_clearance_m"]
        failures, borderline, counted, pose_error = check_trace_contacts.check(trace, 1e-4)
        os.remove(trace)
        return {"scenario": scenario, "planner": planner, "trial": t["trial"], "seed": t["seed"], "why": why,
                "contacts": out["contacts"], "collisions": out["collisions"], "min_clearance_m": out["min_clearance_m"],
                "reproduces_bench_line": same, "replay_agrees": not failures, "failures": failures,
                "borderline": len(borderline), "pose_error_m": pose_error}

    with ThreadPoolExecutor(max_workers=a.jobs) as ex:
        results = list(ex.map(run, chosen))
    report = {
        "bench_dir": a.bench_dir,
        "max_per_row": a.max_per_row,
        "sample": a.sample,
        "near_m": a.near,
        "checked": len(results),
        "with_contacts": sum(r["contacts"] > 0 for r in results),
        "contacts": sum(r["contacts"] for r in results),
        "collisions": sum(r["collisions"] for r in results),
        "all_reproduce": all(r["reproduces_bench_line"] for r in results),
        "all_replays_agree": all(r["replay_agrees"] for r in results),
        "borderline_overlaps": sum(r["borderline"] for r in results),
        "trials": results,
    }
    with open(os.path.join(a.bench_dir, "contact_check.json"), "w") as f:
        json.dump(report, f, indent=1)
    print(f"verify_contacts: {report['checked']} trials re-run ({report['with_contacts']} with contacts: "
          f"{report['contacts']} contacts, {report['collisions']} collisions); reproduce the bench: "
          f"{report['all_reproduce']}; independent replay agrees: {report['all_replays_agree']}; "
          f"borderline overlaps (< 0.1 mm): {report['borderline_overlaps']}")
    for r in results:
        if not r["reproduces_bench_line"] or not r["replay_agrees"]:
            print("  MISMATCH", r["scenario"], r["planner"], r["trial"], r["failures"][:3])
    return 0 if report["all_reproduce"] and report["all_replays_agree"] else 1


if __name__ == "__main__":
    sys.exit(main())
