#!/usr/bin/env python3
"""Prints the Table II comparison (ours at 300 trials beside the paper's) as Markdown rows."""
import json, sys

paper = {  # (collision rate, travel time, accel/decel, success rate); None: not reported
    ("stationary_crowd", "const-speed"): (0.177, 24.19, 0.0, 1.0),
    ("stationary_crowd", "reactive"): (None, None, None, 0.0),
    ("stationary_crowd", "pomdp-pref-vel"): (0.0, 27.27, 46.6, 0.97),
    ("stationary_crowd", "pomdp-porca"): (0.0, 24.19, 45.1, 1.0),
    ("oncoming_crowd", "const-speed"): (0.063, 34.63, 0.0, 1.0),
    ("oncoming_crowd", "reactive"): (0.0, 75.72, 128.0, 1.0),
    ("oncoming_crowd", "pomdp-pref-vel"): (0.0, 62.57, 141.4, 0.977),
    ("oncoming_crowd", "pomdp-porca"): (0.0, 34.63, 104.8, 1.0),
    ("plaza_150", "const-speed"): (0.033, 71.38, 0.0, 1.0),
    ("plaza_150", "dynamic-hybrid-astar"): (0.023, 50.46, 36.1, 1.0),
    ("plaza_150", "reactive"): (0.0, 183.11, 128.8, 0.817),
    ("plaza_150", "pomdp-pref-vel"): (0.0, 105.20, 190.7, 0.91),
    ("plaza_150", "pomdp-porca"): (0.0, 74.36, 157.6, 0.963),
}

def fmt(m, digits):
    v = m["value"]
    if v is None:
        return "-"
    lo, hi = m["ci95"]
    return f"{v:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"

def p(x, digits):
    return "-" if x is None else f"{x:.{digits}f}"

s = json.load(open(sys.argv[1] if len(sys.argv) > 1 else "results/table2/summary.json"))
print("| scenario | planner | collision rate over arrivals (the paper's): ours [95%] / paper | collision rate over all trials: ours [95%] | travel time s: ours / paper | accel+decel: ours / paper | success rate: ours / paper |")
print("|---|---|---|---|---|---|---|")
order = ["stationary_crowd", "oncoming_crowd", "plaza_150"]
for sc in order:
    for r in s["rows"]:
        if r["scenario"] != sc:
            continue
        pp = paper.get((sc, r["planner"]), (None, None, None, None))
        print(f"| {sc} | {r['planner']} | {fmt(r['collision_rate'], 3)} / {p(pp[0], 3)} | "
              f"{fmt(r['collision_rate_all_trials'], 3)} | "
              f"{fmt(r['travel_time_s'], 2)} / {p(pp[1], 2)} | {fmt(r['accel_decel'], 1)} / {p(pp[2], 1)} | "
              f"{fmt(r['success_rate'], 3)} / {p(pp[3], 3)} |")
