"""Scenarios and the tables of what there is, from Python."""
import json

import numpy as np
import pytest

import porca


def test_a_shipped_scenario_loads_and_says_what_it_is():
    s = porca.load_scenario("oncoming_crowd")
    assert s.name == "oncoming_crowd"
    assert s.path.endswith("oncoming_crowd.json")
    assert s.max_speed > 0 and s.time_limit > 0 and s.planner_period > 0
    assert s.goals.shape[1] == 2
    assert len(s.vehicle_start) == 3 and len(s.vehicle_goal) == 2


def test_settings_are_applied_as_set_does():
    s = porca.load_scenario("stationary_crowd", set={"crowd.generators.0.count": 5})
    w = porca.World(s, 3)
    assert len(w.observe().pedestrian_ids) <= 5
    t = s.with_settings(["simulation.time_limit=20"])
    assert t.time_limit == 20 and t.settings == ["crowd.generators.0.count=5", "simulation.time_limit=20"]


def test_a_value_out_of_range_is_an_input_error_naming_the_field():
    with pytest.raises(porca.InputError) as e:
        porca.load_scenario("stationary_crowd", set=["vehicle.max_speed=-3"])
    assert "max_speed" in str(e.value) and "-3" in str(e.value)
    assert isinstance(e.value, ValueError)


def test_a_malformed_file_is_an_input_error(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"name": "x", "vehicle": ')
    with pytest.raises(porca.InputError) as e:
        porca.load_scenario(str(bad))
    assert "bad.json" in str(e.value)
    missing = tmp_path / "none.json"
    with pytest.raises(porca.InputError):
        porca.load_scenario(str(missing))
    with pytest.raises(porca.InputError):
        porca.load_scenario(str(tmp_path))  # a directory


def test_the_tables_list_every_planner_model_and_metric_with_parameters():
    planners = {p["name"]: p for p in porca.planners()}
    for name in ["const-speed", "reactive", "dynamic-hybrid-astar", "pomdp-pref-vel", "pomdp-porca"]:
        assert name in planners
    trials = [p for p in planners["pomdp-porca"]["params"] if p["name"] == "trials"]
    assert trials and trials[0]["kind"] == "integer" and trials[0]["range"]
    models = {m["name"] for m in porca.models()}
    assert {"porca", "orca", "social-force"} <= models
    metrics = {m["name"]: m for m in porca.metrics()}
    assert metrics["success_rate"]["table2"]
    json.dumps(porca.planners())  # plain data


def test_bad_planner_names_and_params_are_input_errors():
    with pytest.raises(porca.InputError) as e:
        porca.make_planner("pomdp-porka")
    assert "pomdp-porca" in str(e.value)  # the known ones are listed
    with pytest.raises(porca.InputError):
        porca.make_planner("pomdp-porca", {"no_such_param": 1})
    with pytest.raises(porca.InputError) as e:
        porca.make_planner("pomdp-porca", {"trials": -5}, scenario="plaza_150")
    assert "trials" in str(e.value)
