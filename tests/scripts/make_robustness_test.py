#!/usr/bin/env python3
"""scripts/make_robustness.py judges the adaptive planner's targets (docs/PROTOCOL_ADAPTIVE.md) by
their rules: made-up runs in which each target holds or fails by a known margin."""
import json, os, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "make_robustness.py")


def wilson_row(scenario, planner, trials):
    """A bench summary row from trial lines (only the fields make_robustness.py reads)."""
    arrived = [t for t in trials if t["reached_goal"]]
    def rate(k, n):
        return {"value": k / n if n else None, "ci95": [0.0, 1.0], "count": k, "of": n}
    times = [t["travel_time_s"] for t in arrived]
    return {"scenario": scenario, "planner": planner, "trials": len(trials),
            "success_rate": rate(len(arrived), len(trials)),
            "collision_rate": rate(sum(t["collided"] for t in arrived), len(arrived)),
            "collision_rate_all_trials": rate(sum(t["collided"] for t in trials), len(trials)),
            "travel_time_s": {"value": sum(times) / len(times) if times else None, "ci95": [0, 0], "n": len(times)}}


def write_run(root, name, by_planner):
    """by_planner: {planner: [(reached, collided, travel)]} on stationary_crowd, trials 0..n-1."""
    d = os.path.join(root, name)
    os.makedirs(d)
    rows, lines = [], []
    for planner, results in by_planner.items():
        trials = [{"scenario": "stationary_crowd", "planner": planner, "trial": k, "reached_goal": r,
                   "collided": c, "travel_time_s": t} for k, (r, c, t) in enumerate(results)]
        lines += trials
        rows.append(wilson_row("stationary_crowd", planner, trials))
    with open(os.path.join(d, "trials.jsonl"), "w") as f:
        f.writelines(json.dumps(t) + "\n" for t in lines)
    json.dump({"rows": rows}, open(os.path.join(d, "summary.json"), "w"))
    json.dump({"version": "test", "config": {"planners": list(by_planner)}}, open(os.path.join(d, "manifest.json"), "w"))


def target_line(doc, world):
    section = doc.split("### The adaptive planner's targets")[1]
    return next(line for line in section.splitlines() if line.startswith(f"| {world} | stationary_crowd |"))


def main():
    with tempfile.TemporaryDirectory() as tmp:
        runs = os.path.join(tmp, "runs")
        n = 100
        # PORCA world: POMDP-PORCA arrives in 20 s; the adaptive planner in 21.9 s (1.095x: within
        # 10 %), succeeds in 95 of 100 and collides once (0.01): every target holds.
        write_run(runs, "porca", {"pomdp-porca": [(True, False, 20.0)] * n})
        write_run(runs, "adaptive_porca", {"pomdp-adaptive": [(True, k == 0, 21.9) for k in range(95)] +
                                                             [(False, False, 360.0)] * 5})
        # Social force world: the oracle in 20 s, the adaptive planner in 23.2 s (1.16x: fails),
        # success 94 of 100 (fails), two collisions (0.02: fails).
        write_run(runs, "social-force", {"pomdp-porca": [(True, False, 18.0)] * n})
        write_run(runs, "matched_social-force", {"pomdp-porca": [(True, False, 20.0)] * n})
        write_run(runs, "adaptive_social-force", {"pomdp-adaptive": [(True, k < 2, 23.2) for k in range(94)] +
                                                                    [(False, False, 360.0)] * 6})
        notes = os.path.join(tmp, "notes.md")
        open(notes, "w").write("<!-- tables -->\n")
        doc = os.path.join(tmp, "doc.md")
        subprocess.run([sys.executable, SCRIPT, runs, os.path.join(tmp, "out"), notes, doc], check=True)
        text = open(doc).read()
        porca, sf = target_line(text, "porca"), target_line(text, "social-force")
        cells = [c.strip() for c in porca.split("|")[1:-1]]
        assert cells[3].startswith("holds: 0.950"), porca
        assert cells[4].startswith("holds: 0.010"), porca
        assert cells[5].startswith("holds: 1.095"), porca
        assert cells[6].startswith("holds: 1.095"), porca
        cells = [c.strip() for c in sf.split("|")[1:-1]]
        assert cells[3].startswith("fails: 0.940"), sf
        assert cells[4].startswith("fails: 0.020"), sf
        assert cells[5].startswith("fails: 1.160"), sf  # against the matched run, not the 18 s one
        assert cells[6] == "-", sf
    print("make_robustness_test: the adaptive targets are judged by their rules")


if __name__ == "__main__":
    main()
