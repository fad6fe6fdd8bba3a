"""Python planners in the real benchmark: the same files, resumable, across processes."""
import json
import os
import signal
import subprocess
import sys
import time

import pytest

import porca
from conftest import cli, summary_rows, trial_lines, without_timing
from planners_for_tests import NaNSteering, NoOp, Raises, SlowDown, WrongType

SCENARIOS = ["oncoming_crowd", "stationary_crowd"]


def test_a_python_planner_is_a_planner_of_the_registry():
    name = porca.register_planner(SlowDown)
    assert name == "slow-down"
    entry = [p for p in porca.planners() if p["name"] == name][0]
    assert [p["name"] for p in entry["params"]] == ["gap", "cruise"]
    assert porca.register_planner(SlowDown) == name  # again: a no-op

    class Other(porca.Planner):
        name = "slow-down"

        def decide(self, obs, rng):
            return porca.Command()

    with pytest.raises(porca.InputError):
        porca.register_planner(Other)

    class ConstSpeed(porca.Planner):
        def decide(self, obs, rng):
            return porca.Command()

    with pytest.raises(porca.InputError):
        porca.register_planner(ConstSpeed)  # a built-in planner's name


def test_its_bench_is_the_same_in_one_and_two_processes(tmp_path):
    kw = dict(scenarios=SCENARIOS, planners=[SlowDown, "const-speed", "pomdp-porca"], trials=3, seed=4,
              params={"pomdp-porca": {"trials": 20, "rollout_model_range": 0}, SlowDown: {"gap": 2.5}}, progress=False)
    one = porca.bench(out=str(tmp_path / "one"), **kw)
    two = porca.bench(out=str(tmp_path / "two"), processes=2, **kw)
    assert trial_lines(tmp_path / "one") == trial_lines(tmp_path / "two")
    assert summary_rows(tmp_path / "one") == summary_rows(tmp_path / "two")
    assert [without_timing(r) for r in one["rows"]] == [without_timing(r) for r in two["rows"]]
    assert not os.path.exists(str(tmp_path / "two") + ".shards")
    rows = {(r["scenario"], r["planner"]): r for r in one["rows"]}
    assert rows[("oncoming_crowd", "slow-down")]["trials"] == 3
    assert "const_speed" in rows[("oncoming_crowd", "const-speed")]  # matched to POMDP-PORCA's speed
    manifest = json.loads((tmp_path / "one" / "manifest.json").read_text())
    assert manifest["status"] == "complete"
    line = json.loads((tmp_path / "one" / "trials.jsonl").read_text().splitlines()[0])
    for f in ["trials.jsonl", "summary.json", "summary.csv", "manifest.json"]:
        assert (tmp_path / "two" / f).is_file()
    assert line["trial"] in range(3)


def test_a_cpp_planners_trials_are_the_same_from_python_and_the_cli(tmp_path):
    porca.bench(scenarios=SCENARIOS, planners=["reactive", "const-speed"], trials=4, seed=9,
                out=str(tmp_path / "py"), progress=False)
    cli("bench", "--scenarios", ",".join(SCENARIOS), "--planners", "reactive,const-speed", "--trials", "4",
        "--seed", "9", "--out", str(tmp_path / "cli"))
    assert trial_lines(tmp_path / "py") == trial_lines(tmp_path / "cli")
    assert summary_rows(tmp_path / "py") == summary_rows(tmp_path / "cli")


def test_its_shards_merge_with_the_cli_and_from_python_alike(tmp_path):
    kw = dict(scenarios=SCENARIOS, planners=[SlowDown, "pomdp-porca", "const-speed"], trials=3, seed=6,
              params={SlowDown: {"gap": 4}, "pomdp-porca": {"trials": 20, "rollout_model_range": 0}}, progress=False)
    porca.bench(out=str(tmp_path / "whole"), **kw)
    for k in (1, 2):
        porca.bench(out=str(tmp_path / f"s{k}"), shard=f"{k}/2", **kw)
    shards = [str(tmp_path / "s1"), str(tmp_path / "s2")]
    porca.merge(shards, str(tmp_path / "py"), progress=False)
    cli("merge", *shards, "--out", str(tmp_path / "cli"))  # the CLI does not know slow-down: it needs not
    for merged in ("py", "cli"):
        assert trial_lines(tmp_path / merged) == trial_lines(tmp_path / "whole")
        assert summary_rows(tmp_path / merged) == summary_rows(tmp_path / "whole")
    # Shards that lack a trial are refused (merge runs none of the shards' trials itself).
    lines = (tmp_path / "s2" / "trials.jsonl").read_text().splitlines()
    kept = [line for line in lines if json.loads(line)["planner"] != "slow-down"]
    (tmp_path / "s2" / "trials.jsonl").write_text("".join(line + "\n" for line in kept))
    r = cli("merge", *shards, "--out", str(tmp_path / "cut"), check=False)
    assert r.returncode == 2 and "missing" in r.stderr


WORKER = """
import sys
sys.path.insert(0, {here!r})
import porca
from planners_for_tests import SlowDown
porca.bench(scenarios={scenarios!r}, planners=[SlowDown], trials=40, seed=2, out={out!r},
            threads=1, processes={processes}, resume={resume}, progress=False)
"""


def run_worker(out, processes=1, resume=False, kill_after_lines=None):
    here = os.path.dirname(os.path.abspath(__file__))
    code = WORKER.format(here=here, scenarios=SCENARIOS, out=str(out), processes=processes, resume=resume)
    p = subprocess.Popen([sys.executable, "-c", code], env=dict(os.environ), start_new_session=True)
    if kill_after_lines is None:
        assert p.wait(timeout=600) == 0
        return
    trials = os.path.join(str(out), "trials.jsonl")
    deadline = time.time() + 300
    while time.time() < deadline and p.poll() is None:
        if os.path.exists(trials) and sum(1 for _ in open(trials)) >= kill_after_lines:
            break
        time.sleep(0.02)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()


def test_its_bench_survives_a_kill_and_resumes_to_the_same_run(tmp_path):
    run_worker(tmp_path / "whole")
    run_worker(tmp_path / "killed", kill_after_lines=5)
    n = sum(1 for _ in open(tmp_path / "killed" / "trials.jsonl"))
    assert 5 <= n < 80
    porca.bench(scenarios=SCENARIOS, planners=[SlowDown], trials=40, seed=2, out=str(tmp_path / "killed"),
                threads=1, resume=True, progress=False)
    assert trial_lines(tmp_path / "whole") == trial_lines(tmp_path / "killed")
    assert summary_rows(tmp_path / "whole") == summary_rows(tmp_path / "killed")


def test_a_bench_in_processes_resumes_after_a_kill(tmp_path):
    run_worker(tmp_path / "whole")
    out = tmp_path / "p"
    here = os.path.dirname(os.path.abspath(__file__))
    code = WORKER.format(here=here, scenarios=SCENARIOS, out=str(out), processes=2, resume=False)
    p = subprocess.Popen([sys.executable, "-c", code], env=dict(os.environ), start_new_session=True)
    shard = str(out) + ".shards/1-of-2/trials.jsonl"
    deadline = time.time() + 300
    while time.time() < deadline and p.poll() is None:
        if os.path.exists(shard) and sum(1 for _ in open(shard)) >= 3:
            break
        time.sleep(0.02)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    run_worker(out, processes=2, resume=True)
    assert trial_lines(tmp_path / "whole") == trial_lines(out)
    assert summary_rows(tmp_path / "whole") == summary_rows(out)


@pytest.mark.parametrize("planner,message", [(Raises, "gives up"), (WrongType, "porca.Command"),
                                              (NaNSteering, "steering")])
def test_a_planner_that_misbehaves_fails_the_run_with_an_exception(tmp_path, planner, message):
    with pytest.raises(porca.InputError) as e:
        porca.bench(scenarios=["oncoming_crowd"], planners=[planner], trials=2, out=str(tmp_path / "b"),
                    progress=False)
    assert message in str(e.value)
    manifest = json.loads((tmp_path / "b" / "manifest.json").read_text())
    assert manifest["status"] == "failed"
    with pytest.raises(ValueError):
        porca.run_trial("oncoming_crowd", planner, 1)


def test_bad_bench_requests_are_input_errors(tmp_path):
    with pytest.raises(porca.InputError):
        porca.bench(scenarios=["oncoming_crowd"], planners=[NoOp], trials=0, out=str(tmp_path / "a"))
    with pytest.raises(porca.InputError):
        porca.bench(scenarios=["oncoming_crowd"], planners=[SlowDown], trials=1, out=str(tmp_path / "b"),
                    params={SlowDown: {"gap": 1000}})
    with pytest.raises(porca.InputError):
        porca.bench(scenarios=["oncoming_crowd"], planners=[NoOp], trials=1, out=str(tmp_path / "c"),
                    processes=0)
    (tmp_path / "d").mkdir()
    (tmp_path / "d" / "x").write_text("")
    with pytest.raises(porca.InputError):
        porca.bench(scenarios=["oncoming_crowd"], planners=[NoOp], trials=1, out=str(tmp_path / "d"),
                    processes=2)
