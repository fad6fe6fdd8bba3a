#!/usr/bin/env python3
"""Writes results/regression.json from a full benchmark run: per scenario and planner, the
success and collision rates the CI's 10-trial run must stay within.

    scripts/make_regression.py [BENCH_DIR]   (default results/table2; reads summary.json and trials.jsonl)

Two things can happen to CI's run (`porca bench --trials 10 --seed 1`), and each bound admits both:
- The code plans as the full run's did. Then CI's trials are the full run's trials 0-9 (per-trial
  seeds depend only on the base seed, the scenario and the trial), and their rates are known: a
  bound never rejects them, so the committed code passes its own check. (Const-Speed's speed is
  POMDP-PORCA's mean over CI's 10 trials, not over 300, so its trials are close, not equal.)
- The code plans differently but as well. Then CI's 10 trials are, in effect, a new sample of the
  full run's rates: the 95 % binomial half-width at 10 trials for the full run's rate, plus 0.10
  absolute, as the margin around that rate.
A bound is the looser of the two. Trials 0-9 can be atypical: in the K = 100 table they hold 3 of
Const-Speed's 13 oncoming collisions (0.3 against 0.043 over 300).
"""
import json
import math
import os
import sys

n = 10
d = sys.argv[1] if len(sys.argv) > 1 else "results/table2"
summary = json.load(open(os.path.join(d, "summary.json")))
first = {}
for line in open(os.path.join(d, "trials.jsonl")):
    t = json.loads(line)
    if t["trial"] < n:
        first.setdefault((t["scenario"], t["planner"]), []).append(t)


def first_rates(key):
    """Success and collision rate (over successful trials, as the summary has it) of trials 0..n-1."""
    trials = first.get(key, [])
    if len(trials) != n:
        sys.exit(f"make_regression: {d}/trials.jsonl has {len(trials)} of trials 0-{n - 1} for {key}")
    arrived = [t for t in trials if t["reached_goal"]]
    return len(arrived) / n, (sum(t["collided"] for t in arrived) / len(arrived) if arrived else None)


def tol(p):
    return 1.96 * math.sqrt(p * (1 - p) / n) + 0.10


rows = []
for r in summary["rows"]:
    key = (r["scenario"], r["planner"])
    s = r["success_rate"]["value"] or 0.0
    c = r["collision_rate"]["value"]
    s10, c10 = first_rates(key)
    row = {"scenario": r["scenario"], "planner": r["planner"],
           "min_success_rate": round(min(s10, max(0.0, s - tol(s))), 3)}
    if s - tol(s) <= 0.0:
        row["max_success_rate"] = round(max(s10, min(1.0, s + tol(s))), 3)
    if c is not None:
        row["max_collision_rate"] = round(max(c10 or 0.0, min(1.0, c + tol(c))), 3)
    rows.append(row)
json.dump({"source": os.path.join(d, "summary.json"), "trials": n, "rows": rows},
          open("results/regression.json", "w"), indent=2)
print(f"wrote results/regression.json ({len(rows)} rows)")
