#!/usr/bin/env python3
"""scripts/same_trials.py --shared and scripts/trace_timeline.py on made-up runs and traces."""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.join(HERE, "..", "..", "scripts")


def run(script, *args):
    p = subprocess.run([sys.executable, os.path.join(SCRIPTS, script), *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def write_run(directory, trials):
    os.makedirs(directory)
    with open(os.path.join(directory, "trials.jsonl"), "w") as f:
        for t in trials:
            f.write(json.dumps(t) + "\n")


def trial(scenario, k, travel, stats, wall=1.0):
    return {"scenario": scenario, "planner": "p", "trial": k, "travel_time_s": travel, "wall_time_s": wall,
            "planner_stats": stats}


def check_shared(tmp):
    ref, same, other = (os.path.join(tmp, n) for n in ("ref", "same", "other"))
    write_run(ref, [trial("a", 0, 10.0, {"x": 1}), trial("a", 1, 11.0, {"x": 2}), trial("b", 0, 5.0, {"x": 3})])
    # A run under way (trial a/1 not yet there), a newer statistic, other wall times: the same.
    write_run(same, [trial("a", 0, 10.0, {"x": 1, "new": 7}, wall=9.0), trial("b", 0, 5.0, {"x": 3})])
    code, out, _ = run("same_trials.py", "--shared", ref, same)
    assert code == 0, out
    assert "a: 1 shared trials, 1 equal" in out and "b: 1 shared trials, 1 equal" in out, out
    write_run(other, [trial("a", 0, 10.0, {"x": 1}), trial("b", 0, 5.5, {"x": 4})])
    code, out, _ = run("same_trials.py", "--shared", ref, other)
    assert code == 1, out
    assert "b: 1 shared trials, 0 equal; first: p trial 0: travel_time_s, planner_stats.x" in out, out


def check_timeline(tmp):
    vehicle = {"length": 2.0, "width": 1.0}
    steps = []
    for k, (x, speed, person_x, hold) in enumerate([(0.0, 1.0, 5.0, False), (0.3, 0.0, 1.2, True), (0.3, 0.0, 1.5, False)]):
        steps.append({"t": k / 3.0, "vehicle": {"x": x, "y": 0.0, "heading": 0.0, "speed": speed,
                                              "action": "DECELERATE" if hold else "MAINTAIN"},
                      "pedestrians": [[7, x + person_x, 0.0, -1.0, 0.0, 0, 1.0]],
                      "decision": {"bounds": [[0, -5.0, -1.0], [1, -3.0, -1.0], [2, -4.0, -1.0]],
                                   "behaviours": [[7, [0.2, 0.8]]], **({"keep_clear_hold": True} if hold else {})}})
    trace = {"pedestrian_fields": ["id", "x", "y", "vx", "vy", "hidden_intention", "hidden_patience"],
             "pedestrian_radii": [[7, 0.3]], "map": {"vehicle": vehicle, "obstacles": [[[0, 2], [4, 2], [4, 3], [0, 3]]]},
             "steps": steps}
    path = os.path.join(tmp, "trace.json")
    with open(path, "w") as f:
        json.dump(trace, f)
    code, out, err = run("trace_timeline.py", path)
    assert code == 0, err
    lines = out.splitlines()
    assert len(lines) == 4, out
    # The person 1.2 m ahead of a 2 m footprint's centre, radius 0.3: clearance -0.1, touching.
    assert "-0.10 #7 (+1.2,+0.0) 1.00 [0.20 0.80]" in lines[1] and " hold" in lines[1], lines[1]
    assert "gap=1.50" in lines[0] and "lower A/M/D=-5/-3/-4" in lines[0], lines[0]
    assert lines[3] == "standstill decisions: 2; someone touching: 1 (50%)", lines[3]
    code, _, err = run("trace_timeline.py", os.path.join(tmp, "missing.json"))
    assert code == 2 and "missing.json" in err, err


def main():
    with tempfile.TemporaryDirectory() as tmp:
        check_shared(tmp)
        check_timeline(tmp)
    print("trace_tools_test: same_trials --shared and trace_timeline read what they are given")


if __name__ == "__main__":
    main()
