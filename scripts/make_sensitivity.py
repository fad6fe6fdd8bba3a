#!/usr/bin/env python3
"""Writes docs/SENSITIVITY.md (docs/PROTOCOL.md, section 6) from results/table2 (the defaults)
and results/sensitivity/CELL/ (each choice varied alone, 100 trials per cell).

    scripts/make_sensitivity.py [TABLE2_DIR] [SENSITIVITY_DIR] [OUT_MD]

Every comparison is paired: a cell's trial k has the same seed as the default's trial k, so the
difference is taken trial by trial (success and collision over all trials: the mean of per-trial
differences; travel time: over the trials where both arrived) with a 95 % Student t interval.
A cell whose run is not complete is listed as not run; nothing here is typed in by hand.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_robustness import mean_ci, wilson  # noqa: E402  (one copy of the interval formulas)

T2 = sys.argv[1] if len(sys.argv) > 1 else "results/table2"
SD = sys.argv[2] if len(sys.argv) > 2 else "results/sensitivity"
OUT = sys.argv[3] if len(sys.argv) > 3 else "docs/SENSITIVITY.md"
SCEN = ["stationary_crowd", "oncoming_crowd", "plaza_150"]
PLANNERS = ["const-speed", "reactive", "dynamic-hybrid-astar", "pomdp-pref-vel", "pomdp-porca"]
N = 100  # trials per cell: the default's arm is Table II's trials 0..N-1

# (cell, choice, the setting, the protocol's default for it): the order of docs/PROTOCOL.md.
CELLS = [
    ("budget_0.3s", "budget", "0.3 s wall clock per decision, one core", "100 trials per decision"),
    ("rollout_pref_vel", "rollout model", "Pref-Vel beyond the footprint (range 0)", "the planner's model for all"),
    ("rollout_1m", "rollout model", "Pref-Vel beyond 1 m of the footprint", "the planner's model for all"),
    ("leaf_resume", "leaf value", "resume v_max", "keep the last speed"),
    ("gate_0.05", "collision gate in the planner", "0.05 m/s", "0 (any speed)"),
    ("depth_5mm", "contact depth counted", "deeper than 5 mm", "any overlap"),
    ("depth_10mm", "contact depth counted", "deeper than 10 mm", "any overlap"),
    ("density_10", "stationary density", "10 people", "20 people"),
    ("density_30", "stationary density", "30 people", "20 people"),
    ("density_40", "stationary density", "40 people", "20 people"),
    ("noise_additive", "control noise", "additive (a standing vehicle creeps)", "only on a commanded speed > 0"),
]
DEPTH = {"depth_5mm": "collided_5mm", "depth_10mm": "collided_10mm"}


def lines(d):
    return [json.loads(x) for x in open(os.path.join(d, "trials.jsonl"))]


def by_key(trials, collided="collided"):
    out = {}
    for t in trials:
        t = dict(t)
        t["collided"] = bool(t[collided])
        out[(t["scenario"], t["planner"], t["trial"])] = t
    return out


def load_cells():
    """{cell: {(scenario, planner, trial): trial}} for the complete cells, and their manifests."""
    cells, manifests = {}, {}
    table2 = lines(T2)
    for name, *_ in CELLS:
        if name in DEPTH:
            if not all(DEPTH[name] in t for t in table2):
                continue  # a table made before the depth meters
            cells[name] = by_key([t for t in table2 if t["trial"] < N], DEPTH[name])
            manifests[name] = json.load(open(os.path.join(T2, "manifest.json")))
            continue
        d = os.path.join(SD, name)
        mf = os.path.join(d, "manifest.json")
        if not os.path.exists(mf) or json.load(open(mf)).get("status") != "complete":
            continue
        cells[name] = by_key(lines(d))
        manifests[name] = json.load(open(mf))
    return by_key([t for t in table2 if t["trial"] < N]), cells, manifests


def partial_status(name):
    """A cell's status when it has no complete run: not run, or how far its run got."""
    mf = os.path.join(SD, name, "manifest.json")
    if not os.path.exists(mf):
        return "**not run**"
    c = json.load(open(mf))["config"]
    planned = len(c["scenarios"]) * len(c["planners"]) * c["trials"]
    done = len(lines(os.path.join(SD, name)))
    return f"**partial** ({done} of {planned} trials; not used below)"


def row_stats(trials):
    arrived = [t for t in trials if t["reached_goal"]]
    return {
        "success": sum(t["reached_goal"] for t in trials) / len(trials),
        "collision_all": sum(t["collided"] for t in trials) / len(trials),
        "collision": (sum(t["collided"] for t in arrived) / len(arrived)) if arrived else None,
        "travel": (sum(t["travel_time_s"] for t in arrived) / len(arrived)) if arrived else None,
        "accel_decel": (sum(t["accelerations"] + t["decelerations"] for t in arrived) / len(arrived)) if arrived else None,
        "n": len(trials),
        "collisions_k": sum(t["collided"] for t in trials),
    }


def rows_of(trials):
    rows = {}
    for (sc, p, _), t in trials.items():
        rows.setdefault((sc, p), []).append(t)
    return {k: row_stats(v) for k, v in rows.items()}


def paired(default, cell, sc, p):
    keys = sorted(k for k in cell if k[0] == sc and k[1] == p and k in default)
    ds = mean_ci([float(cell[k]["reached_goal"]) - float(default[k]["reached_goal"]) for k in keys])
    dc = mean_ci([float(cell[k]["collided"]) - float(default[k]["collided"]) for k in keys])
    both = [k for k in keys if cell[k]["reached_goal"] and default[k]["reached_goal"]]
    dt = mean_ci([cell[k]["travel_time_s"] - default[k]["travel_time_s"] for k in both])
    return ds, dc, dt, len(keys)


def f(x, d=3):
    return "-" if x is None else f"{x:.{d}f}"


def diff(m, d=3):
    if m["value"] is None:
        return "-"
    return f"{m['value']:+.{d}f} [{m['ci95'][0]:+.{d}f}, {m['ci95'][1]:+.{d}f}]"


def trials_per_decision(cell, sc, p):
    xs = [t["despot_trials_per_decision"] for k, t in cell.items() if k[0] == sc and k[1] == p
          and "despot_trials_per_decision" in t]
    return sum(xs) / len(xs) if xs else None


def cell_table(name, default, cell):
    out = ["| scenario | planner | success (default -> cell, paired diff [95%]) | collision rate, all trials | "
           "travel s (each over its arrivals; diff over both arrived) | trials per decision |", "|---|---|---|---|---|---|"]
    # The default over the cell's own trials: a partial or shorter cell is compared like for like.
    d_rows, c_rows = rows_of({k: t for k, t in default.items() if k in cell}), rows_of(cell)
    for sc in SCEN:
        for p in PLANNERS:
            if (sc, p) not in c_rows:
                continue
            dr, cr = d_rows[(sc, p)], c_rows[(sc, p)]
            ds, dc, dt, n = paired(default, cell, sc, p)
            tpd = trials_per_decision(cell, sc, p) if name == "budget_0.3s" else None
            out.append(f"| {sc} | {p} | {f(dr['success'])} -> {f(cr['success'])}, {diff(ds)} | "
                       f"{f(dr['collision_all'])} -> {f(cr['collision_all'])}, {diff(dc)} | "
                       f"{f(dr['travel'], 1)} -> {f(cr['travel'], 1)}, {diff(dt, 1)} (n = {dt['n']}) | "
                       f"{f(tpd, 0)} |")
    return "\n".join(out)


def claims(rows):
    """The claims of docs/PROTOCOL.md section 5 on `rows` ({(scenario, planner): row_stats}):
    [(claim, holds or None when a row is missing)]."""
    def r(sc, p, k):
        x = rows.get((sc, p))
        return None if x is None else x[k]
    out = []
    pp = [r(sc, "pomdp-porca", "collision") for sc in SCEN]
    out.append(("POMDP-PORCA: zero collisions", None if None in pp else all(x == 0 for x in pp)))
    ps = [r(sc, "pomdp-porca", "success") for sc in SCEN]
    out.append(("POMDP-PORCA: success >= 0.96", None if None in ps else all(x >= 0.96 for x in ps)))
    cs = [r(sc, "const-speed", "collision_all") for sc in SCEN]
    out.append(("Const-Speed collides", None if None in cs else any(x > 0 for x in cs)))
    dh = r("plaza_150", "dynamic-hybrid-astar", "collision_all")
    out.append(("Dynamic-Hybrid-A* collides (plaza)", None if dh is None else dh > 0))
    rs = r("stationary_crowd", "reactive", "success")
    out.append(("Reactive: 0 success, stationary", None if rs is None else rs == 0))
    pv = r("stationary_crowd", "pomdp-pref-vel", "success")
    out.append(("POMDP-Pref-Vel ~0.970 success, stationary", None if pv is None else abs(pv - 0.970) <= 0.05))
    for sc in SCEN:
        rivals = ["reactive", "pomdp-pref-vel"]
        mine_t, mine_a = r(sc, "pomdp-porca", "travel"), r(sc, "pomdp-porca", "accel_decel")
        if mine_t is None or any((sc, p) not in rows for p in rivals):
            out.append((f"{sc}: POMDP-PORCA faster and smoother", None))
            continue
        faster = all(r(sc, p, "travel") is None or mine_t < r(sc, p, "travel") for p in rivals)
        smoother = all(r(sc, p, "accel_decel") is None or mine_a < r(sc, p, "accel_decel") for p in rivals)
        out.append((f"{sc}: POMDP-PORCA faster and smoother", faster and smoother))
    return out


def verdict(b):
    return "-" if b is None else ("holds" if b else "**no**")


def main():
    default, cells, manifests = load_cells()
    d_rows = rows_of(default)
    t2 = json.load(open(os.path.join(T2, "manifest.json")))
    text = ["# Sensitivity: every free choice varied alone", "",
            "The protocol (docs/PROTOCOL.md, section 6) names the choices the paper leaves open or that our",
            "implementation had to make; each is varied here alone against the protocol's defaults, on",
            f"trials 0-{N - 1} of each scenario, paired with the same trials of Table II (`results/table2`,",
            f"version {t2.get('version')}, protocol {t2.get('protocol', {}).get('commit')}). Runs: `scripts/sensitivity.sh` into",
            "`results/sensitivity/CELL/`; this page: `scripts/make_sensitivity.py`, from those files only.", "",
            "Each table: the default's value -> the cell's, then the paired difference (cell minus default,",
            "trial by trial on shared seeds) with its 95 % Student t interval. Success and collision rate are",
            "over all trials (a planner cannot lower its collision rate by failing); travel time over the",
            "trials where both arrived (n pairs shown).", "", "## The cells", "",
            "| choice | cell | protocol default | status | version |", "|---|---|---|---|---|"]
    for name, choice, setting, dflt in CELLS:
        status = "run" if name in cells else partial_status(name)
        if name in DEPTH:
            status = "from Table II's trials" if name in cells else "**not run** (Table II predates the depth meters)"
        version = manifests[name].get("version") if name in manifests else "-"
        text.append(f"| {choice} | {setting} (`{name}`) | {dflt} | {status} | {version} |")
    text += ["", "## The paper's claims under each choice", "",
             "Judged by the rules of docs/PROTOCOL.md section 5 on 100 trials per row: the cell's rows where the",
             "cell ran them, the default's (Table II trials 0-99) elsewhere.", ""]
    names = ["default"] + [n for n, *_ in CELLS if n in cells]
    base = claims(d_rows)
    text.append("| claim | " + " | ".join(names) + " |")
    text.append("|---" * (len(names) + 1) + "|")
    per_cell = {"default": base}
    for n in names[1:]:
        merged = dict(d_rows)
        merged.update(rows_of(cells[n]))
        per_cell[n] = claims(merged)
    for i, (claim, _) in enumerate(base):
        text.append(f"| {claim} | " + " | ".join(verdict(per_cell[n][i][1]) for n in names) + " |")
    for name, choice, setting, _ in CELLS:
        if name not in cells:
            continue
        text += ["", f"## {choice}: {setting} (`{name}`)", "", cell_table(name, default, cells[name])]
    missing = [n for n, *_ in CELLS if n not in cells and n not in DEPTH]
    if missing:
        text += ["", "## Not run yet", "",
                 "These cells are in the protocol but have no complete run in `results/sensitivity/`: " +
                 ", ".join(f"`{m}`" for m in missing) + ". `scripts/sensitivity.sh PORCA " + " ".join(missing) +
                 "` runs them (each resumes where it stopped)."]
    open(OUT, "w").write("\n".join(text) + "\n")
    print(f"make_sensitivity: wrote {OUT} ({len(cells)} cells of {len(CELLS)})")


if __name__ == "__main__":
    main()
