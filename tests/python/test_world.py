"""The world stepped from Python is the world the CLI runs."""
import json
import math

import numpy as np
import pytest

import porca
from conftest import cli, cli_run, without_timing

# One scenario each, the cheap ones for the expensive planners. These test the path from Python to
# the C++ planner and world, not the planner: POMDP-PORCA plans with Pref-Vel rollouts
# (rollout_model_range 0), which is the same code path at a fifth of the exact default's cost
# (minutes under the sanitizers otherwise).
CHEAP = {"pomdp-porca": {"rollout_model_range": 0}}
CASES = [("const-speed", "plaza_150", 3), ("reactive", "oncoming_crowd", 4),
         ("dynamic-hybrid-astar", "stationary_crowd", 5), ("pomdp-pref-vel", "oncoming_crowd", 6),
         ("pomdp-porca", "stationary_crowd", 7)]


def cli_params(planner: str) -> list:
    return [a for k, v in CHEAP.get(planner, {}).items() for a in ("--param", f"{planner}.{k}={v}")]


@pytest.mark.parametrize("planner,scenario,seed", CASES)
def test_a_builtin_planner_driven_from_python_gives_the_clis_record(planner, scenario, seed):
    world = porca.run_trial(scenario, planner, seed, params=CHEAP.get(planner))
    ours = without_timing(world.result())
    theirs = without_timing(cli_run(scenario, planner, seed, *cli_params(planner)))
    assert ours == theirs


def test_the_trace_is_the_clis_too(tmp_path):
    world = porca.run_trial("oncoming_crowd", "pomdp-porca", 2, params=CHEAP["pomdp-porca"], trace=True)
    path = tmp_path / "cli.json"
    cli("run", "--scenario", "oncoming_crowd", "--planner", "pomdp-porca", "--seed", "2", "--trace", str(path),
        *cli_params("pomdp-porca"))
    assert json.loads(world.trace()) == json.loads(path.read_text())


def test_observations_are_arrays_in_si_units():
    w = porca.World("plaza_150", 1)
    obs = w.observe()
    n = len(obs.pedestrian_ids)
    assert n > 0
    assert obs.pedestrian_positions.shape == (n, 2)
    assert obs.pedestrian_velocities.shape == (n, 2)
    assert obs.pedestrian_radii.shape == (n,)
    assert obs.vehicle_pose.shape == (3,)
    assert obs.path.shape[1] == 2 and obs.path_length > 0
    assert obs.time == 0.0 and w.time == 0.0
    w.step(porca.Command(porca.SpeedAction.ACCELERATE))
    assert w.time == pytest.approx(w.scenario.planner_period)
    assert w.observe().vehicle_speed > 0


def test_bad_commands_are_exceptions_not_crashes():
    with pytest.raises(porca.InputError):
        porca.Command(steering=float("nan"))
    with pytest.raises(porca.InputError):
        porca.Command(target_speed=float("inf"))
    with pytest.raises(porca.InputError):
        porca.Command(target_speed=-1.0)
    with pytest.raises(porca.InputError):
        porca.Command(action=5)
    with pytest.raises(porca.InputError):
        porca.Command(path=[[0, 0]])
    w = porca.World("oncoming_crowd", 1)
    with pytest.raises(TypeError):
        w.step("accelerate")


def test_a_world_refuses_steps_after_its_end_and_records_once():
    s = porca.load_scenario("oncoming_crowd", set={"simulation.time_limit": 2})
    w = porca.World(s, 1)
    steps = 0
    while not w.done:
        w.step(porca.Command())
        steps += 1
    assert steps == math.ceil(2 / s.planner_period - 1e-9)
    with pytest.raises(RuntimeError):
        w.step(porca.Command())
    r = w.result()
    assert r["decisions"] == steps and not r["reached_goal"]
    with pytest.raises(RuntimeError):
        w.trace()  # no trace asked for


def test_a_decisions_rng_cannot_be_used_after_the_decision():
    kept = []

    class Keeper(porca.Planner):
        name = "keeper"

        def decide(self, obs, rng):
            kept.append(rng)
            return porca.Command()

    w = porca.World("oncoming_crowd", 1)
    p = porca.make_planner(porca.register_planner(Keeper))
    p.decide(w.observe(), w.planner_rng)
    with pytest.raises(RuntimeError):
        kept[0].uniform()


def test_the_planner_stream_is_the_trials():
    a = porca.World("oncoming_crowd", 11).planner_rng
    b = porca.World("oncoming_crowd", 11).planner_rng
    assert [a.next() for _ in range(3)] == [b.next() for _ in range(3)]
    r = porca.Rng(5)
    xs = [r.uniform(2, 3) for _ in range(100)]
    assert all(2 <= x < 3 for x in xs)
    assert r.integer(7) in range(7)


def test_ground_truth_is_there_for_instruments():
    w = porca.World("plaza_150", 2)
    t = w.truth()
    assert t["positions"].shape == t["goals"].shape
    assert len(t["ids"]) == len(t["intentions"])
