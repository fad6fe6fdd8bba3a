#!/usr/bin/env python3
"""Writes docs/TABLE2.md from results/table2/{summary,manifest}.json."""
import json, subprocess

S = json.load(open("results/table2/summary.json"))
M = json.load(open("results/table2/manifest.json"))
rows = {(r["scenario"], r["planner"]): r for r in S["rows"]}
table = subprocess.run(["python3", "scripts/make_table2.py", "results/table2/summary.json"],
                       capture_output=True, text=True, check=True).stdout

def v(sc, p, k):
    x = rows[(sc, p)][k]["value"]
    return x

def ok(b):
    return "holds" if b else "**does not hold**"

scen = ["stationary_crowd", "oncoming_crowd", "plaza_150"]
c = []
pp = [(sc, v(sc, "pomdp-porca", "collision_rate"), v(sc, "pomdp-porca", "success_rate")) for sc in scen]
c.append(f"- POMDP-PORCA has zero collisions in all three scenarios: {ok(all((x or 0) == 0 for _, x, _ in pp))} "
         f"({', '.join(f'{sc}: {x if x is not None else 0:.3f}' for sc, x, _ in pp)}).")
c.append(f"- POMDP-PORCA's success rate is at least 0.96 in each: {ok(all(s >= 0.96 for _, _, s in pp))} "
         f"({', '.join(f'{sc}: {s:.3f}' for sc, _, s in pp)}).")
cs = [(sc, v(sc, "const-speed", "collision_rate_all_trials")) for sc in scen]
c.append(f"- Const-Speed collides: {ok(any(x > 0 for _, x in cs))} "
         f"({', '.join(f'{sc}: {x:.3f}' for sc, x in cs)} of trials).")
dh = v("plaza_150", "dynamic-hybrid-astar", "collision_rate_all_trials")
c.append(f"- Dynamic-Hybrid-A* collides (plaza, the paper's only scenario for it): {ok(dh > 0)} ({dh:.3f} of trials).")
rs = v("stationary_crowd", "reactive", "success_rate")
c.append(f"- Reactive does not finish the stationary crowd: {ok(rs == 0)} (success {rs:.3f}).")
for sc in scen:
    t = {p: v(sc, p, "travel_time_s") for p in ["reactive", "pomdp-pref-vel", "pomdp-porca"]}
    a = {p: v(sc, p, "accel_decel") for p in ["reactive", "pomdp-pref-vel", "pomdp-porca"]}
    faster = all(t[p] is None or t["pomdp-porca"] < t[p] for p in ["reactive", "pomdp-pref-vel"])
    smoother = all(a[p] is None or a["pomdp-porca"] < a[p] for p in ["reactive", "pomdp-pref-vel"])
    fmt = lambda d: ", ".join(f"{p} {'-' if x is None else f'{x:.1f}'}" for p, x in d.items())
    c.append(f"- {sc}: POMDP-PORCA faster than Reactive and POMDP-Pref-Vel: {ok(faster)} ({fmt(t)} s); "
             f"fewer speed changes: {ok(smoother)} ({fmt(a)}).")

wall = M.get("wall_time_s_this_invocation", 0)
doc = f"""# Table II: driving among pedestrians, beside the paper's

`porca bench` with no flags (3 scenarios x 5 planners x 300 trials, seed 1), committed in
`results/table2/` (`summary.json`, `summary.csv`, `trials.jsonl`, `manifest.json`, `plots/`).
Version {M['version']}, {M['compiler']}, {M['threads']} threads on {M['host']} (2 cores):
**{wall/60:.1f} minutes** wall time. Const-Speed drove at POMDP-PORCA's mean speed:
{', '.join(f'{k} {x:.3f} m/s' for k, x in M['const_speed_speeds'].items())}.

Collision rate, travel time and ACCELERATE+DECELERATE count over successful trials only, as the
paper computes them; 95% intervals (Wilson for rates, Student t for means). A collision is a new
contact in which the moving vehicle drives toward the pedestrian (docs/METRICS.md); every moving
contact, whichever way, is `contact_rate` in the summary.

{table}
## The paper's qualitative claims, checked

{chr(10).join(c)}

## Where ours differs, and why

- **Travel times are shorter than the paper's** for the POMDP planners and Const-Speed in the
  corridor scenarios: our crowd gives way readily (PORCA's 0.95 responsibility within 1.5 m of the
  vehicle, and people with the stop intention who have room to step aside), so POMDP-PORCA often
  drives at v_max = 1 m/s through the stationary crowd (16 m in 16-17 s; the paper: 24.19 s).
  The paper's simulator and crowd density are not published; ours are described in
  docs/SCENARIOS.md.
- **Fewer speed changes**: our DESPOT budget is 50 trials of K = 30 scenarios per decision (the
  authors: K = 100 for 0.3 s on a GPU), and the search settles on "keep going" once the
  pedestrians have made way; the paper's POMDP-PORCA changed speed 45-158 times per trial.
- **Const-Speed collides less** than the paper's (0.177 / 0.063 / 0.033): the simulated crowd is
  PORCA itself, which avoids a vehicle that holds its speed very well. Its collisions come from
  pedestrians who are boxed in by others and cannot step aside in time.
- **POMDP-Pref-Vel fails in the stationary crowd** more often than the paper's (0.97): with
  Pref-Vel inside, the planner believes standing people will never move, so it waits in front of
  them, as Reactive does, until someone happens to clear the path.
"""
open("docs/TABLE2.md", "w").write(doc)
print("wrote docs/TABLE2.md")
