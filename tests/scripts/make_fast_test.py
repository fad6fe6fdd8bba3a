#!/usr/bin/env python3
"""scripts/make_fast.py judges the fast configuration (docs/PROTOCOL_FAST.md) by its rules: made-up
runs in which each rule holds or fails by a known margin."""
import json, os, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "make_fast.py")
SCENARIOS = ["stationary_crowd", "oncoming_crowd", "plaza_150"]


def trial(scenario, planner, k, reached, collided, travel, moves=10):
    return {"scenario": scenario, "planner": planner, "trial": k, "reached_goal": reached, "collided": collided,
            "travel_time_s": travel, "accelerations": moves, "decelerations": moves,
            "mean_speed": 10.0 / travel}


def write_run(d, trials, status="complete"):
    os.makedirs(d)
    with open(os.path.join(d, "trials.jsonl"), "w") as f:
        f.writelines(json.dumps(t) + "\n" for t in trials)
    json.dump({"version": "test", "status": status}, open(os.path.join(d, "manifest.json"), "w"))


def judge(tmp, name, fast, decisions):
    """Runs make_fast.py on results/table2-like exact trials (every scenario: 100 arrivals in 40 s,
    no collision) and `fast`; returns the page."""
    t2 = os.path.join(tmp, "table2")
    if not os.path.exists(t2):
        write_run(t2, [trial(sc, "pomdp-porca", k, True, False, 40.0) for sc in SCENARIOS for k in range(100)])
    write_run(os.path.join(tmp, name), fast)
    dec = os.path.join(tmp, name + ".jsonl")
    with open(dec, "w") as f:
        for i, (config, median, p99) in enumerate(decisions):
            f.write(json.dumps({"round": i, "configuration": config, "ms": {"median": median, "p99": p99},
                                "rollout_steps_per_decision": 100.0}) + "\n")
    out = os.path.join(tmp, name + ".md")
    subprocess.run([sys.executable, SCRIPT, t2, os.path.join(tmp, name), dec, out], check=True,
                   stdout=subprocess.DEVNULL)
    return open(out).read()


def rule_line(page, scenario, start):
    return next(l for l in page.splitlines() if l.startswith(f"| {scenario} | {start}"))


def main():
    with tempfile.TemporaryDirectory() as tmp:
        # Every rule holds: one more collision in 100 (+0.01), 4 % slower in the plaza, success
        # 2 fewer in the standing crowd (-0.02); decisions 30 / 90 ms in the median round.
        fast = []
        for sc in SCENARIOS:
            for k in range(100):
                reached = not (sc == "stationary_crowd" and k < 2)
                fast.append(trial(sc, "pomdp-porca", k, reached, sc == "oncoming_crowd" and k == 0,
                                  41.6 if sc == "plaza_150" else 40.0))
        page = judge(tmp, "holds", fast, [("exact", 80, 240), ("fast", 29, 95), ("fast", 30, 90), ("fast", 40, 120)])
        assert "Table II preserved: **yes**" in page, page
        assert "A tenth of the paper's budget (median <= 33 ms, p99 <= 100 ms): **yes**" in page, page
        assert rule_line(page, "stationary_crowd", "success difference").endswith("| holds |")
        assert "The verdicts are unchanged: **no** (POMDP-PORCA: zero collisions: holds -> no)." in page, page
        # Each rule fails once: 3 fewer arrivals, two collisions, 6 % slower; decisions 34 ms.
        fast = []
        for sc in SCENARIOS:
            for k in range(100):
                reached = not (sc == "stationary_crowd" and k < 3)
                fast.append(trial(sc, "pomdp-porca", k, reached, sc == "oncoming_crowd" and k < 2,
                                  42.4 if sc == "plaza_150" else 40.0))
        page = judge(tmp, "fails", fast, [("fast", 34, 90)])
        assert "Table II preserved: **no**" in page, page
        assert "A tenth of the paper's budget (median <= 33 ms, p99 <= 100 ms): **no**" in page, page
        assert rule_line(page, "stationary_crowd", "success difference").endswith("| **no** |")
        assert rule_line(page, "oncoming_crowd", "collision-rate difference").endswith("| **no** |")
        assert rule_line(page, "plaza_150", "travel-time difference").endswith("| **no** |")
        assert rule_line(page, "plaza_150", "success difference").endswith("| holds |")
        assert "The verdicts are unchanged: **no** (POMDP-PORCA: zero collisions: holds -> no)." in page, page
        # The exact planner's own trials: nothing changes.
        page = judge(tmp, "same", [trial(sc, "pomdp-porca", k, True, False, 40.0) for sc in SCENARIOS for k in range(100)],
                     [("fast", 30, 90)])
        assert "Table II preserved: **yes**" in page and "The verdicts are unchanged: **yes**." in page, page
        # A run that has not finished is judged on nothing.
        d = os.path.join(tmp, "partial")
        write_run(d, fast[:10], status="running")
        out = os.path.join(tmp, "partial.md")
        subprocess.run([sys.executable, SCRIPT, os.path.join(tmp, "table2"), d, os.path.join(tmp, "none.jsonl"), out],
                       check=True, stdout=subprocess.DEVNULL)
        page = open(out).read()
        assert "**The run is not complete** (10 trials so far)" in page and "preserved" not in page, page
    print("make_fast_test: the fast configuration is judged by its rules")


if __name__ == "__main__":
    main()
