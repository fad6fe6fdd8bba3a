#!/usr/bin/env python3
"""A trial stepped by hand: observe, decide, step, then the trace watched in a browser through
`porca replay` (docs/REPLAY.md).

    PYTHONPATH=build/release/python python3 examples/python/step_loop.py --porca build/release/apps/porca
"""
import argparse
import os
import subprocess
import tempfile

import numpy as np

import porca


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenario", default="oncoming_crowd")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--porca", default="build/release/apps/porca", help="the porca binary, for replay")
    parser.add_argument("-o", "--out", default="step_loop.html")
    args = parser.parse_args()

    world = porca.World(args.scenario, args.seed, planner="step-loop", trace=True)
    while not world.done:
        obs = world.observe()
        # Brake while anyone is within 2.5 m of the vehicle, else speed up.
        near = np.hypot(*(obs.pedestrian_positions - obs.vehicle_pose[:2]).T) < 2.5 if len(obs.pedestrian_ids) else []
        action = porca.SpeedAction.DECELERATE if np.any(near) else porca.SpeedAction.ACCELERATE
        world.step(porca.Command(action))
    record = world.result()
    print(f"reached goal: {record['reached_goal']}, travel time {record['travel_time_s']:.1f} s, "
          f"collisions {record['collisions']}")
    with tempfile.TemporaryDirectory() as tmp:
        trace = os.path.join(tmp, "trace.json")
        porca.write_file(trace, world.trace())
        subprocess.run([args.porca, "replay", trace, "-o", args.out, "--force"], check=True)
    print(f"open {args.out} in a browser")


if __name__ == "__main__":
    main()
