#!/usr/bin/env python3
"""Writes docs/TABLE2.md from results/table2/: summary.json, manifest.json, trials.jsonl,
contact_check.json (scripts/verify_contacts.py) and previous_summary.json (the committed table
this one replaced). Every number and every "holds" in the page comes from those files; the
prose in scripts/table2_notes.md is the part a person wrote, after reading them."""
import json
import os
import subprocess
import sys

D = sys.argv[1] if len(sys.argv) > 1 else "results/table2"
S = json.load(open(f"{D}/summary.json"))
M = json.load(open(f"{D}/manifest.json"))
P = json.load(open(f"{D}/previous_summary.json")) if os.path.exists(f"{D}/previous_summary.json") else None
PM = f"{D}/previous_manifest.json"
P_VERSION = json.load(open(PM)).get("version", "unknown") if os.path.exists(PM) else "unknown"
C = json.load(open(f"{D}/contact_check.json")) if os.path.exists(f"{D}/contact_check.json") else None
T = [json.loads(line) for line in open(f"{D}/trials.jsonl")]
rows = {(r["scenario"], r["planner"]): r for r in S["rows"]}
SCEN = ["stationary_crowd", "oncoming_crowd", "plaza_150"]
PLANNERS = ["const-speed", "reactive", "dynamic-hybrid-astar", "pomdp-pref-vel", "pomdp-porca"]
table = subprocess.run(["python3", "scripts/make_table2.py", f"{D}/summary.json"],
                       capture_output=True, text=True, check=True).stdout


def v(sc, p, k, src=rows):
    r = src.get((sc, p))
    return None if r is None else r[k]["value"]


def ok(b):
    return "holds" if b else "**does not hold**"


def f(x, d):
    return "-" if x is None else f"{x:.{d}f}"


def claims():
    c = []
    pp = [(sc, v(sc, "pomdp-porca", "collision_rate"), v(sc, "pomdp-porca", "success_rate")) for sc in SCEN]
    c.append(f"- POMDP-PORCA has zero collisions in all three scenarios: {ok(all((x or 0) == 0 for _, x, _ in pp))} "
             f"({', '.join(f'{sc}: {f(x, 3)}' for sc, x, _ in pp)}).")
    c.append(f"- POMDP-PORCA's success rate is at least 0.96 in each: {ok(all(s >= 0.96 for _, _, s in pp))} "
             f"({', '.join(f'{sc}: {s:.3f}' for sc, _, s in pp)}).")
    cs = [(sc, v(sc, "const-speed", "collision_rate_all_trials")) for sc in SCEN]
    c.append(f"- Const-Speed collides: {ok(any(x > 0 for _, x in cs))} "
             f"({', '.join(f'{sc}: {x:.3f}' for sc, x in cs)} of trials).")
    dh = v("plaza_150", "dynamic-hybrid-astar", "collision_rate_all_trials")
    c.append(f"- Dynamic-Hybrid-A* collides (plaza, the paper's only scenario for it): {ok(dh > 0)} ({dh:.3f} of trials).")
    rs = v("stationary_crowd", "reactive", "success_rate")
    c.append(f"- Reactive does not finish the stationary crowd: {ok(rs == 0)} (success {rs:.3f}).")
    pv = v("stationary_crowd", "pomdp-pref-vel", "success_rate")
    c.append(f"- POMDP-Pref-Vel finishes the stationary crowd about as often as the paper's 0.970 (within 0.05): "
             f"{ok(abs(pv - 0.970) <= 0.05)} ({pv:.3f}).")
    for sc in SCEN:
        rivals = ["reactive", "pomdp-pref-vel"]
        t = {p: v(sc, p, "travel_time_s") for p in rivals + ["pomdp-porca"]}
        a = {p: v(sc, p, "accel_decel") for p in rivals + ["pomdp-porca"]}
        faster = all(t[p] is None or t["pomdp-porca"] < t[p] for p in rivals)
        smoother = all(a[p] is None or a["pomdp-porca"] < a[p] for p in rivals)
        fmt = lambda d: ", ".join(f"{p} {f(x, 1)}" for p, x in d.items())
        c.append(f"- {sc}: POMDP-PORCA faster than Reactive and POMDP-Pref-Vel: {ok(faster)} ({fmt(t)} s); "
                 f"fewer speed changes: {ok(smoother)} ({fmt(a)}).")
    return "\n".join(c)


def before_after(previous, name, now=None):
    """previous -> now, per row of this table; `now`: another summary instead of this table."""
    if previous is None:
        return f"(no {name})"
    prev = {(r["scenario"], r["planner"]): r for r in previous["rows"]}
    cur = rows if now is None else {(r["scenario"], r["planner"]): r for r in now["rows"]}
    out = ["| scenario | planner | success: before -> now | collision rate: before -> now | travel time s: before -> now | accel+decel: before -> now |",
           "|---|---|---|---|---|---|"]
    for sc in SCEN:
        for p in PLANNERS:
            if (sc, p) not in rows:
                continue
            cell = lambda k, d: f"{f(v(sc, p, k, prev), d)} -> {f(v(sc, p, k, cur), d)}"
            out.append(f"| {sc} | {p} | {cell('success_rate', 3)} | {cell('collision_rate', 3)} | "
                       f"{cell('travel_time_s', 2)} | {cell('accel_decel', 1)} |")
    return "\n".join(out)


def capped(cap):
    """The rows with more contact trials than the check re-ran."""
    counts = {}
    for t in T:
        if t["contacts"] > 0:
            counts[(t["scenario"], t["planner"])] = counts.get((t["scenario"], t["planner"]), 0) + 1
    over = [f"{p} in {s} ({n})" for (s, p), n in sorted(counts.items()) if n > cap]
    return "" if not over else (f" More trials with contacts than the cap, so {cap} of them checked: " +
                                ", ".join(over) + ".")


def contact_check():
    if C is None:
        return "Not run for this table (scripts/verify_contacts.py)."
    summary = {k: C[k] for k in C if k not in ("trials", "disagreements", "mismatches")}
    lines = [f"`scripts/verify_contacts.py {D}` re-ran trials with traces and re-played each trace with",
             "independent geometry (scripts/check_trace_contacts.py): the trials that counted a contact, then",
             f"those that came within {100 * C['near_m']:.0f} cm of a pedestrian (at most {C['max_per_row']} per scenario and planner together,",
             f"contacts first: `--max-per-row {C['max_per_row']}`), and a seeded sample of {C['sample']} more per row." +
             capped(C["max_per_row"]) +
             " Its summary (`contact_check.json`):", "",
             "```", json.dumps(summary, indent=1), "```"]
    bad = C.get("disagreements") or C.get("mismatches")
    lines.append("")
    lines.append("Disagreements: " + ("none." if not bad else json.dumps(bad)[:2000]))
    return "\n".join(lines)


def freezes():
    out = []
    for sc in SCEN:
        for p in PLANNERS:
            stuck = [t for t in T if t["scenario"] == sc and t["planner"] == p and not t["reached_goal"]]
            if not stuck:
                continue
            stuck.sort(key=lambda t: t["trial"])
            ex = stuck[0]
            out.append(f"| {sc} | {p} | {len(stuck)} | {', '.join(str(t['trial']) for t in stuck[:8])}"
                       f"{' ...' if len(stuck) > 8 else ''} | `porca run --scenario {sc} --planner {p} "
                       f"--bench-trial {ex['trial']} --trace t.json && porca replay t.json -o t.html` |")
    if not out:
        return "Every trial reached its goal."
    return "\n".join(["| scenario | planner | trials that did not arrive | trial indices | watch the first |",
                      "|---|---|---|---|---|"] + out)


def budget():
    """The POMDP planners' search as the manifest says it ran: the defaults, or --param values."""
    params = M["config"].get("params", {})
    get = lambda k, default: params.get(f"pomdp-porca.{k}", default)
    if not params:
        return ("at the defaults of its version (docs/PLANNERS.md: K = 100 scenarios, 100 DESPOT trials per "
                "decision, every pedestrian by the planner's model in the tree and the rollouts, the collision "
                "penalty at any speed)")
    same = all(params.get(k.replace("pomdp-porca.", "pomdp-pref-vel.")) == x
               for k, x in params.items() if k.startswith("pomdp-porca."))
    model_range = get('rollout_model_range', '?')
    walkers = ("pedestrians not touching the footprint" if model_range in ("0", "0.0")
               else f"pedestrians beyond {model_range} m of the footprint")
    text = (f"K = {get('scenarios', '?')} scenarios for {get('trials', '?')} DESPOT trials per decision, "
            f"rollouts of {get('rollout_depth', '?')} steps with {walkers} walking by Pref-Vel in them")
    return text + (" (both POMDP planners)" if same else " (POMDP-PORCA; POMDP-Pref-Vel: see the manifest)")


def command():
    params = M["config"].get("params", {})
    return "`porca bench`" + ("".join(f" `--param {k}={x}`" for k, x in sorted(params.items())) if params
                              else " with no flags")


FILES = ", ".join(f"`{n}`" for n in ["summary.json", "summary.csv", "trials.jsonl", "manifest.json", "plots/",
                                    "contact_check.json", "previous_summary.json", "previous_manifest.json"]
                  if os.path.exists(f"{D}/{n.rstrip('/')}"))
wall = M.get("wall_time_s_this_invocation", 0)
trial_wall = sum(t["wall_time_s"] for t in T)
pomdp_wall = sum(t["wall_time_s"] for t in T if t["planner"].startswith("pomdp"))
# A resumed run's manifest times only its last invocation: estimate from the trials' own times.
share = f"{100*pomdp_wall/max(trial_wall, 1e-9):.0f} % of them POMDP trials"
WALL_TEXT = (f"**{wall/60:.1f} minutes** wall time ({trial_wall/60:.1f} trial-minutes, {share})"
             if not M.get("resumed") else
             f"about **{trial_wall/60/M['threads']:.0f} minutes** wall time ({trial_wall/60:.1f} "
             f"trial-minutes over the {M['threads']} threads, {share}; the run was resumed, and the "
             f"manifest times and names the version of its last invocation, {wall/60:.1f} minutes)")
doc = f"""# Table II: driving among pedestrians, beside the paper's

{command()} (3 scenarios x 5 planners x 300 trials, seed 1), committed in
`results/table2/` ({FILES}). Version {M['version']}, {M['compiler']},
{M['threads']} threads on {M['host']} (2 cores): {WALL_TEXT}. Made under the protocol of
docs/PROTOCOL.md as of commit {M.get('protocol', {}).get('commit', 'none')}: the POMDP planners search {budget()}; the paper's is K = 100 in 0.3 s of wall clock
(docs/SENSITIVITY.md runs that budget too). Const-Speed drove at POMDP-PORCA's mean
speed: {', '.join(f'{k} {x:.3f} m/s' for k, x in M['const_speed_speeds'].items())}.

This page is written by `scripts/make_table2_doc.py` from those files.

Collision rate, travel time and ACCELERATE+DECELERATE count over successful trials only, as the
paper computes them; 95% intervals (Wilson for rates, Student t for means). A contact is an
overlap of the vehicle's footprint and a pedestrian at any moment of a step, measured in
continuous time (`models::swept_contact`), judged at its first moment with the vehicle moving
faster than 0.05 m/s; it is a collision when the vehicle then drives toward the pedestrian
(docs/METRICS.md). Every moving contact, whichever way, is `contact_rate` in the summary.

{table}
## The paper's qualitative claims, checked

{claims()}

## Against the previous committed table

`previous_summary.json` is the table this one replaced (version {P_VERSION}): the same scenarios,
seeds and metrics, with the planner approximated where the protocol now takes the paper's
(docs/PROTOCOL.md section 1; docs/SENSITIVITY.md measures each approximation alone).

{before_after(P, "previous_summary.json")}

## Contacts re-measured from the traces

{contact_check()}

## Trials that did not arrive (time limit 360 s)

{freezes()}

{open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "table2_notes.md")).read().strip()}
"""
open("docs/TABLE2.md", "w").write(doc)
print("wrote docs/TABLE2.md")
