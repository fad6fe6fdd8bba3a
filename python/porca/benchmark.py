"""What Python costs (docs/PYTHON.md, "Speed"): a benchmark that prints figures, not a test.

    PYTHONPATH=build/release/python python3 -m porca.benchmark --porca build/release/apps/porca

1. The world driven from Python against the CLI: a Const-Speed plaza_150 trial stepped by
   porca.run_trial (a Python loop calling the C++ planner each period) and by `porca run` (the C++
   loop), seeds interleaved; each side's figure is the record's realtime_factor (simulated over
   wall seconds from the world's construction to its record), so process start-up and scenario
   loading count on neither side. Goal: Python at least 0.8x the CLI.
2. A no-op Python planner in the benchmark: the decision time the trial loop measures around
   decide() (the GIL taken, the observation copied into Python, the call, the command checked)
   over every decision of a plaza_150 trial. Goal: at most 50 us.
Medians over rounds; the machine is printed with them.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import tempfile

import porca


class NoOp(porca.Planner):
    """Keeps the speed (the benchmark's no-op planner)."""

    name = "benchmark-no-op"

    def decide(self, obs, rng):
        return porca.Command()


def machine() -> str:
    model = platform.processor() or "?"
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{model}, {os.cpu_count()} cores, Python {platform.python_version()}"


def cli_factor(porca_bin: str, scenario: str, seed: int) -> float:
    out = subprocess.run([porca_bin, "run", "--scenario", scenario, "--planner", "const-speed", "--seed", str(seed)],
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out)["realtime_factor"]


def python_factor(scenario: str, seed: int) -> float:
    return porca.run_trial(scenario, "const-speed", seed).result()["realtime_factor"]


def no_op_decision_us(scenario: str, trials: int, seed: int) -> list[float]:
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "b")
        porca.bench(scenarios=[scenario], planners=[NoOp], trials=trials, seed=seed, out=out, threads=1,
                    progress=False)
        with open(os.path.join(out, "trials.jsonl")) as f:
            return [1000.0 * json.loads(line)["planning_ms"]["mean"] for line in f if line.strip()]


def main() -> None:
    parser = argparse.ArgumentParser(description="What Python costs: world steps and decision overhead")
    parser.add_argument("--porca", default="build/release/apps/porca", help="the porca binary of the same build")
    parser.add_argument("--scenario", default="plaza_150")
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    print(f"machine: {machine()}")
    cli, py = [], []
    for seed in range(1, args.rounds + 1):  # interleaved: the machine's drift hits both sides alike
        cli.append(cli_factor(args.porca, args.scenario, seed))
        py.append(python_factor(args.scenario, seed))
    ratios = [p / c for p, c in zip(py, cli)]
    print(f"{args.scenario} const-speed realtime factor, median of {args.rounds}: CLI {statistics.median(cli):.0f}x, "
          f"Python loop {statistics.median(py):.0f}x; Python / CLI {statistics.median(ratios):.3f} "
          f"(min {min(ratios):.3f}, max {max(ratios):.3f}; goal >= 0.8)")
    us = no_op_decision_us(args.scenario, args.rounds, 1)
    print(f"no-op Python planner in the benchmark, {args.scenario}: mean decision {statistics.median(us):.1f} us "
          f"(median over {len(us)} trials; min {min(us):.1f}, max {max(us):.1f}; goal <= 50)")


if __name__ == "__main__":
    main()
