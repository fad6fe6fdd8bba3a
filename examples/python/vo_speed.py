#!/usr/bin/env python3
"""A velocity-obstacle speed controller written in Python, benchmarked beside POMDP-PORCA on the
paper's three scenarios by porca's own benchmark (docs/PYTHON.md).

    PYTHONPATH=build/release/python python3 examples/python/vo_speed.py --trials 20 --out runs/vo
    PYTHONPATH=build/release/python python3 examples/python/plot_summary.py runs/vo

The planner keeps to the path and chooses among the paper's three speed actions the fastest one
whose straight-line drive over the next `horizon` seconds stays `margin` metres clear of every
person walking on at their present velocity (a velocity obstacle along the path).
"""
import argparse

import numpy as np

import porca


class VoSpeed(porca.Planner):
    """Fastest speed action that stays clear of everyone's constant-velocity future."""

    name = "vo-speed"
    params = {
        "horizon": porca.Param(3.0, 0.5, 10.0, "s", "how far ahead people are extrapolated"),
        "margin": porca.Param(0.4, 0.0, 2.0, "m", "clearance kept beyond the vehicle's and people's sizes"),
    }

    def decide(self, obs, rng):
        x, y, heading = obs.vehicle_pose
        period = obs.scenario.planner_period
        vmax = obs.scenario.max_speed
        direction = np.array([np.cos(heading), np.sin(heading)])
        rel = obs.pedestrian_positions - np.array([x, y])
        vel = obs.pedestrian_velocities
        reach = obs.pedestrian_radii + 0.8 + self.margin  # 0.8 m: about half the scooter's length
        times = np.linspace(0.0, self.horizon, 13)
        candidates = [(porca.SpeedAction.ACCELERATE, min(obs.vehicle_speed + period, vmax)),
                      (porca.SpeedAction.MAINTAIN, obs.vehicle_speed),
                      (porca.SpeedAction.DECELERATE, max(obs.vehicle_speed - period, 0.0))]
        for action, speed in candidates:
            if len(rel) == 0 or self._clear(rel, vel, reach, direction * speed, times):
                self.last_stats = {"speed_choice": float(speed)}
                return porca.Command(action)
        self.last_stats = {"speed_choice": 0.0}
        return porca.Command(porca.SpeedAction.DECELERATE)

    @staticmethod
    def _clear(rel, vel, reach, ego_velocity, times):
        # Each person's offset from the vehicle at each time: rel + (v_person - v_ego) t.
        offsets = rel[None, :, :] + (vel - ego_velocity)[None, :, :] * times[:, None, None]
        distance = np.hypot(offsets[..., 0], offsets[..., 1])
        ahead = offsets @ (ego_velocity / max(np.linalg.norm(ego_velocity), 1e-9)) > -0.5
        return not np.any((distance < reach[None, :]) & ahead)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--out", default="runs/vo-speed")
    parser.add_argument("--processes", type=int, default=2)
    parser.add_argument("--resume", action="store_true")
    args = parser.parse_args()
    summary = porca.bench(scenarios=["stationary_crowd", "oncoming_crowd", "plaza_150"],
                          planners=[VoSpeed, "pomdp-porca"], trials=args.trials, out=args.out,
                          processes=args.processes, resume=args.resume)
    def shown(metric, digits):
        return "-" if metric["value"] is None else f"{metric['value']:.{digits}f}"

    for row in summary["rows"]:
        print(f"{row['scenario']:18} {row['planner']:12} success {shown(row['success_rate'], 3)}  "
              f"collisions {shown(row['collision_rate'], 3)}  travel {shown(row['travel_time_s'], 1)} s")


if __name__ == "__main__":  # bench's worker processes import this file: the run only here
    main()
