#!/usr/bin/env python3
"""Writes docs/FAST.md: the fast configuration of POMDP-PORCA against the exact one, judged by the
rules of docs/PROTOCOL_FAST.md, from committed runs only.

    scripts/make_fast.py [TABLE2_DIR] [FAST_RUN_DIR] [DECISIONS_JSONL] [OUT_MD]

TABLE2_DIR (results/table2) holds the exact planner's trials, FAST_RUN_DIR (results/fast/rollout_1m)
the same trials with rollout_model_range=1, DECISIONS_JSONL (results/fast/decisions.jsonl) the
interleaved planner-bench rounds of scripts/fast_decisions.sh. A run that is not complete is
reported as such and judged on nothing.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_robustness import mean_ci, median  # noqa: E402  (one copy of the interval formulas)
from make_sensitivity import SCEN, by_key, claims, diff, f, lines, rows_of as rows, verdict  # noqa: E402

T2 = sys.argv[1] if len(sys.argv) > 1 else "results/table2"
FAST = sys.argv[2] if len(sys.argv) > 2 else "results/fast/rollout_1m"
DECISIONS = sys.argv[3] if len(sys.argv) > 3 else "results/fast/decisions.jsonl"
OUT = sys.argv[4] if len(sys.argv) > 4 else "docs/FAST.md"
PLANNER = "pomdp-porca"
# docs/PROTOCOL_FAST.md, section 4.
MIN_SUCCESS_DIFF, MAX_COLLISION_DIFF, MAX_TRAVEL_RATIO = -0.02, 0.01, 0.05
MAX_MEDIAN_MS, MAX_P99_MS = 33.0, 100.0


def paired(exact, fast, sc):
    keys = sorted(k for k in fast if k[0] == sc and k[1] == PLANNER and k in exact)
    both = [k for k in keys if fast[k]["reached_goal"] and exact[k]["reached_goal"]]
    moves = lambda t: t["accelerations"] + t["decelerations"]  # noqa: E731
    return {
        "n": len(keys),
        "success": mean_ci([float(fast[k]["reached_goal"]) - float(exact[k]["reached_goal"]) for k in keys]),
        "collision": mean_ci([float(fast[k]["collided"]) - float(exact[k]["collided"]) for k in keys]),
        "travel": mean_ci([fast[k]["travel_time_s"] - exact[k]["travel_time_s"] for k in both]),
        "travel_exact": mean_ci([exact[k]["travel_time_s"] for k in both]),
        "accel_decel": mean_ci([float(moves(fast[k]) - moves(exact[k])) for k in both]),
    }


def preserved(d):
    """Rule 1 on one scenario's paired differences: [(what, holds)]."""
    travel_bound = MAX_TRAVEL_RATIO * d["travel_exact"]["value"] if d["travel_exact"]["value"] else None
    return [
        (f"success difference >= {MIN_SUCCESS_DIFF}", d["success"]["value"] >= MIN_SUCCESS_DIFF),
        (f"collision-rate difference <= +{MAX_COLLISION_DIFF}", d["collision"]["value"] <= MAX_COLLISION_DIFF),
        ("travel-time difference <= +5 % of the exact mean",
         None if travel_bound is None else d["travel"]["value"] <= travel_bound),
    ]


def comparison(exact, fast):
    er, fr = rows({k: t for k, t in exact.items() if k in fast}), rows(fast)
    text = ["| scenario | success (exact -> fast, paired diff [95%]) | collision rate, all trials | "
            "travel s over arrivals (diff over both arrived) | accel+decel (diff over both arrived) | trials |",
            "|---|---|---|---|---|---|"]
    verdicts = []
    for sc in SCEN:
        e, x, d = er[(sc, PLANNER)], fr[(sc, PLANNER)], paired(exact, fast, sc)
        text.append(f"| {sc} | {f(e['success'])} -> {f(x['success'])}, {diff(d['success'])} | "
                    f"{f(e['collision_all'])} -> {f(x['collision_all'])}, {diff(d['collision'])} | "
                    f"{f(e['travel'], 1)} -> {f(x['travel'], 1)}, {diff(d['travel'], 1)} (n = {d['travel']['n']}) | "
                    f"{f(e['accel_decel'], 1)} -> {f(x['accel_decel'], 1)}, {diff(d['accel_decel'], 1)} | {d['n']} |")
        verdicts += [(sc, what, ok) for what, ok in preserved(d)]
    return "\n".join(text), verdicts


def matched_speeds(exact, fast):
    """Const-Speed's speed in Table II is POMDP-PORCA's mean speed over its arrivals: its row is
    reported unchanged (docs/PROTOCOL_FAST.md section 2), and the speed it would be matched to here."""
    def speed(trials, sc):
        xs = [t["mean_speed"] for k, t in trials.items() if k[0] == sc and t["reached_goal"]]
        return sum(xs) / len(xs) if xs else None
    cells = ", ".join(f"{sc} {f(speed(exact, sc), 3)} -> {f(speed(fast, sc), 3)}" for sc in SCEN)
    return ("Const-Speed's Table II rows are kept: it drives at POMDP-PORCA's mean speed over arrivals, "
            f"which the fast configuration moves as follows (m/s, exact -> fast): {cells}.")


def decision_rounds():
    """Rule 3: per configuration, the rounds' medians and p99s, and their medians."""
    if not os.path.exists(DECISIONS):
        return None
    by = {}
    for line in open(DECISIONS):
        d = json.loads(line)
        by.setdefault(d["configuration"], []).append(d)
    return {c: {"medians": [d["ms"]["median"] for d in ds], "p99s": [d["ms"]["p99"] for d in ds],
                "median": median([d["ms"]["median"] for d in ds]), "p99": median([d["ms"]["p99"] for d in ds]),
                "rollout_steps": median([d["rollout_steps_per_decision"] for d in ds])} for c, ds in by.items()}


def decision_section():
    r = decision_rounds()
    if r is None:
        return ["Not measured yet: `scripts/fast_decisions.sh` writes " + DECISIONS + "."], None
    text = ["| configuration | median ms, per round | p99 ms, per round | median of the rounds (median / p99) | rollout steps per decision |",
            "|---|---|---|---|---|"]
    for c in ("exact", "fast"):
        if c in r:
            x = r[c]
            text.append(f"| {c} | {', '.join(f'{v:.1f}' for v in x['medians'])} | {', '.join(f'{v:.1f}' for v in x['p99s'])} | "
                        f"{x['median']:.1f} / {x['p99']:.1f} | {x['rollout_steps']:.0f} |")
    ok = None
    if "fast" in r:
        ok = r["fast"]["median"] <= MAX_MEDIAN_MS and r["fast"]["p99"] <= MAX_P99_MS
    return text, ok


def main():
    mf = os.path.join(FAST, "manifest.json")
    manifest = json.load(open(mf)) if os.path.exists(mf) else {}
    t2 = json.load(open(os.path.join(T2, "manifest.json")))
    text = ["# The fast configuration: the paper's planner at a tenth of its budget", "",
            "POMDP-PORCA with `rollout_model_range=1`: in DESPOT's rollouts, people farther than 1 m from the",
            "vehicle's footprint walk by Pref-Vel; the tree keeps PORCA for everyone. docs/PROTOCOL_FAST.md fixed",
            "the run and the rules before the run. This page is written by `scripts/make_fast.py` from",
            f"`{FAST}` (version {manifest.get('version', '-')}) and `{T2}` (the exact planner, version",
            f"{t2.get('version')}), paired trial by trial on shared seeds; differences are fast minus exact, with",
            "95 % Student t intervals.", ""]
    if manifest.get("status") != "complete":
        done = len(lines(FAST)) if os.path.exists(os.path.join(FAST, "trials.jsonl")) else 0
        text += [f"**The run is not complete** ({done} trials so far): nothing is judged yet.", ""]
    else:
        exact = by_key([t for t in lines(T2) if t["planner"] == PLANNER])
        fast = by_key(lines(FAST))
        table, verdicts = comparison(exact, fast)
        text += ["## Table II's POMDP-PORCA rows, exact and fast", "", table, "", matched_speeds(exact, fast), "",
                 "## Rule 1: Table II preserved", "", "| scenario | rule | verdict |", "|---|---|---|"]
        text += [f"| {sc} | {what} | {verdict(ok)} |" for sc, what, ok in verdicts]
        kept = all(ok for _, _, ok in verdicts if ok is not None)
        text += ["", f"Table II preserved: **{'yes' if kept else 'no'}**.", "",
                 "## Rule 2: the headline's verdicts (docs/PROTOCOL.md section 5)", "",
                 "Every other row from results/table2.", "", "| claim | exact | fast |", "|---|---|---|"]
        all_rows = rows(by_key(lines(T2)))
        merged = dict(all_rows)
        merged.update(rows(fast))
        changed = []
        for (claim, a), (_, b) in zip(claims(all_rows), claims(merged)):
            if a != b:
                changed.append(f"{claim}: {verdict(a).strip('*')} -> {verdict(b).strip('*')}")
            text.append(f"| {claim} | {verdict(a)} | {verdict(b)} |")
        text += ["", f"The verdicts are unchanged: **{'no' if changed else 'yes'}**"
                 + (f" ({'; '.join(changed)})." if changed else "."), ""]
    decisions, ok = decision_section()
    text += ["## Rule 3: decision time", "",
             "`scripts/fast_decisions.sh`: `porca planner-bench --scenario plaza_150 --planner pomdp-porca --seeds 1-3",
             "--decisions 40` on one core, the exact and the fast configuration interleaved, three rounds.", "",
             *decisions, ""]
    if ok is not None:
        text += [f"A tenth of the paper's budget (median <= {MAX_MEDIAN_MS:.0f} ms, p99 <= {MAX_P99_MS:.0f} ms): "
                 f"**{'yes' if ok else 'no'}**.", ""]
    open(OUT, "w").write("\n".join(text))
    print(f"make_fast: wrote {OUT}")


if __name__ == "__main__":
    main()
