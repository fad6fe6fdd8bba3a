"""Shared helpers of the Python module's tests (run by CTest: PYTHONPATH holds the build tree's
python/ directory, PORCA_BIN the porca binary of the same build)."""
import json
import os
import subprocess

import pytest

import porca

# Wall-clock fields: the only ones that differ between identical runs.
TIMING = {"planning_ms", "timeouts", "planner_stats", "wall_time_s", "realtime_factor"}


def without_timing(record: dict) -> dict:
    return {k: v for k, v in record.items() if k not in TIMING}


def cli(*args, check=True):
    """The porca binary of this build, run from the source tree."""
    r = subprocess.run([os.environ["PORCA_BIN"], *args], capture_output=True, text=True,
                       cwd=os.environ.get("PORCA_SOURCE_DIR"))
    if check and r.returncode != 0:
        raise AssertionError(f"porca {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r


def cli_run(scenario: str, planner: str, seed: int, *extra) -> dict:
    return json.loads(cli("run", "--scenario", scenario, "--planner", planner, "--seed", str(seed), *extra).stdout)


def trial_lines(directory) -> list:
    """trials.jsonl without timing, in plan order (threads finish in any order)."""
    with open(os.path.join(directory, "trials.jsonl")) as f:
        lines = [without_timing(json.loads(line)) for line in f if line.strip()]
    return sorted(lines, key=lambda r: (r["scenario"], r["planner"], r["trial"]))


def summary_rows(directory) -> list:
    with open(os.path.join(directory, "summary.json")) as f:
        return [without_timing(r) for r in json.load(f)["rows"]]


@pytest.fixture(autouse=True)
def _source_dir():
    """Shipped scenarios are found from the source tree."""
    old = os.getcwd()
    os.chdir(os.environ.get("PORCA_SOURCE_DIR", old))
    yield
    os.chdir(old)
