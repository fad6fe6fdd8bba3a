#!/usr/bin/env python3
"""Writes results/regression.json from a full benchmark summary: per scenario and planner, the
success and collision rates the CI's 10-trial run must stay within. Tolerance = the 95% binomial
half-width at 10 trials for the full run's rate, plus 0.10 absolute (the reduced run is a
different, smaller sample of trials)."""
import json, math, sys

src = sys.argv[1] if len(sys.argv) > 1 else "results/table2/summary.json"
n = 10
rows = []
for r in json.load(open(src))["rows"]:
    s = r["success_rate"]["value"] or 0.0
    c = r["collision_rate"]["value"]
    tol = lambda p: 1.96 * math.sqrt(p * (1 - p) / n) + 0.10
    row = {"scenario": r["scenario"], "planner": r["planner"],
           "min_success_rate": round(max(0.0, s - tol(s)), 3)}
    if s - tol(s) <= 0.0:
        row["max_success_rate"] = round(min(1.0, s + tol(s)), 3)
    if c is not None:
        row["max_collision_rate"] = round(min(1.0, c + tol(c)), 3)
    rows.append(row)
json.dump({"source": src, "trials": n, "rows": rows}, open("results/regression.json", "w"), indent=2)
print(f"wrote results/regression.json ({len(rows)} rows)")
