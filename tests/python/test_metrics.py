"""A metric written in Python enters the summary as a C++ metric does. In a process of its own:
a registered metric stays for the process's life, and other tests compare summaries with the CLI's."""
import json
import os
import subprocess
import sys

CODE = """
import json, sys
import porca

def slow(record):
    return record["mean_speed"] < 0.5

def clearance_cm(record):
    return None if record["min_clearance_m"] is None else 100 * record["min_clearance_m"]

porca.register_metric("slow_trial_rate", slow, meaning="mean speed under 0.5 m/s", aggregate="rate")
porca.register_metric("clearance_cm", clearance_cm, unit="cm", aggregate="median", over="successful")
porca.register_metric("slow_trial_rate", slow, aggregate="rate")  # the same again: a no-op
for bad in [dict(name="success_rate", of=slow), dict(name="Bad Name", of=slow), dict(name="x", of=3),
            dict(name="y", of=slow, aggregate="mode"), dict(name="slow_trial_rate", of=clearance_cm)]:
    try:
        porca.register_metric(**bad)
        sys.exit("accepted " + repr(bad))
    except porca.InputError:
        pass
names = [m["name"] for m in porca.metrics()]
assert "slow_trial_rate" in names and "clearance_cm" in names
summary = porca.bench(scenarios=["oncoming_crowd"], planners=["reactive", "const-speed"], trials=6,
                      out=sys.argv[1], progress=False)
print(json.dumps(summary["rows"]))
"""


def test_a_python_metric_is_in_the_summary_and_its_csv(tmp_path):
    out = tmp_path / "b"
    r = subprocess.run([sys.executable, "-c", CODE, str(out)], capture_output=True, text=True, env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    rows = json.loads(r.stdout.splitlines()[-1])
    trials = [json.loads(line) for line in (out / "trials.jsonl").read_text().splitlines()]
    for row in rows:
        mine = [t for t in trials if t["planner"] == row["planner"]]
        slow = sum(t["mean_speed"] < 0.5 for t in mine)
        assert row["slow_trial_rate"]["count"] == slow and row["slow_trial_rate"]["of"] == len(mine)
        assert "clearance_cm" in row
    header = (out / "summary.csv").read_text().splitlines()[0].split(",")
    assert "slow_trial_rate" in header and "slow_trial_rate_lo" in header


BAD = """
import porca
porca.register_metric("broken", lambda record: 1 / 0)
porca.bench(scenarios=["oncoming_crowd"], planners=["const-speed"], trials=1, out={out!r}, progress=False)
"""


def test_a_metric_that_raises_is_an_exception_not_a_crash(tmp_path):
    r = subprocess.run([sys.executable, "-c", BAD.format(out=str(tmp_path / "b"))], capture_output=True, text=True,
                       env=dict(os.environ))
    assert r.returncode == 1 and "ZeroDivisionError" in r.stderr and "broken" in r.stderr
