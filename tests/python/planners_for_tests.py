"""Python planners the tests run, in a module of their own so that bench's worker processes can
import them."""
import numpy as np

import porca


class SlowDown(porca.Planner):
    """Cruises at `cruise` m/s, braking while anyone is within `gap` m ahead in the lane."""

    name = "slow-down"
    params = {"gap": porca.Param(3.0, 0.5, 20.0, "m", "brake for people this close ahead"),
              "cruise": porca.Param(0.8, 0.1, 1.0, "m/s", "speed when the lane is clear")}

    def decide(self, obs, rng):
        x, y, h = obs.vehicle_pose
        rel = obs.pedestrian_positions - np.array([x, y])
        ahead = rel @ np.array([np.cos(h), np.sin(h)])
        side = rel @ np.array([-np.sin(h), np.cos(h)])
        near = (ahead > 0) & (ahead < self.gap) & (np.abs(side) < 1.2)
        self.last_stats = {"near": float(near.sum()), "noise": rng.uniform()}
        if near.any():
            return porca.Command(porca.SpeedAction.DECELERATE)
        if obs.vehicle_speed < self.cruise - 0.05:
            return porca.Command(porca.SpeedAction.ACCELERATE)
        return porca.Command(porca.SpeedAction.MAINTAIN)


class NoOp(porca.Planner):
    """Keeps the speed: for overhead measurements."""

    def decide(self, obs, rng):
        return porca.Command()


class Raises(porca.Planner):
    def decide(self, obs, rng):
        if obs.time > 1.0:
            raise ValueError("this planner gives up after a second")
        return porca.Command()


class WrongType(porca.Planner):
    def decide(self, obs, rng):
        return "accelerate"


class NaNSteering(porca.Planner):
    def decide(self, obs, rng):
        return porca.Command(steering=float("nan"))
