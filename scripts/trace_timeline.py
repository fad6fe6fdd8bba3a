#!/usr/bin/env python3
"""A trace's decisions as a timeline, to read a trial (docs/ROBUSTNESS.md's worst trials).

  scripts/trace_timeline.py TRACE [--from S] [--to S] [--nearest K]

One line per decision of `porca run --trace TRACE`: time, the vehicle's position and speed, the
action, the footprint's gap to the nearest wall (when the map has walls), the safety layers'
flags (`override`: the safety brake, `hold`: keep-clear), each root action's lower bound (A, M,
D), and the K nearest people: clearance to the footprint (m, below 0 overlapping), id, their
position in the vehicle's frame (ahead, left; m), speed, and the belief's behaviour marginal
when the planner traces one. Then a summary: the share of decisions at a standstill during which
someone touched the vehicle.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_trace_contacts import clearance  # noqa: E402  (footprint rectangle to disc, in its frame)


def clearance_to(vehicle, x, y, half_length, half_width, radius=0.0):
    """(clearance, ahead, left) of a disc at (x, y) from the vehicle's footprint."""
    return clearance(vehicle["x"], vehicle["y"], vehicle["heading"], half_length, half_width, x, y, radius)


def polygon_distance(x, y, polygon):
    best = math.inf
    for (ax, ay), (bx, by) in zip(polygon, polygon[1:] + polygon[:1]):
        ex, ey = bx - ax, by - ay
        t = max(0.0, min(1.0, ((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey or 1.0)))
        best = min(best, math.hypot(x - ax - t * ex, y - ay - t * ey))
    return best


def wall_gap(vehicle, walls, half_length, half_width):
    if not walls:
        return None
    c, s = math.cos(vehicle["heading"]), math.sin(vehicle["heading"])
    corners = [(vehicle["x"] + c * half_length * a - s * half_width * b, vehicle["y"] + s * half_length * a + c * half_width * b)
               for a in (1, -1) for b in (1, -1)]
    gap = min(polygon_distance(x, y, w) for x, y in corners for w in walls)
    for w in walls:  # the walls' vertices against the footprint
        for x, y in w:
            gap = min(gap, clearance_to(vehicle, x, y, half_length, half_width)[0])
    return gap


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("trace")
    ap.add_argument("--from", dest="start", type=float, default=0.0)
    ap.add_argument("--to", dest="end", type=float, default=math.inf)
    ap.add_argument("--nearest", type=int, default=3)
    args = ap.parse_args()
    try:
        with open(args.trace) as f:
            trace = json.load(f)
        fields = {name: i for i, name in enumerate(trace["pedestrian_fields"])}
        radii = dict(trace["pedestrian_radii"])
        car = trace["map"]["vehicle"]
        walls = trace["map"].get("obstacles", [])
        steps = trace["steps"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"trace_timeline.py: {args.trace}: not a porca trace ({e})", file=sys.stderr)
        return 2
    half_length, half_width = 0.5 * car["length"], 0.5 * car["width"]
    standing = touched = 0
    for step in steps:
        decision = step.get("decision")
        if decision is None or not args.start <= step["t"] <= args.end:
            continue
        v = step["vehicle"]
        near = []
        for p in step["pedestrians"]:
            gap, ahead, left = clearance_to(v, p[fields["x"]], p[fields["y"]], half_length, half_width,
                                            radii[p[fields["id"]]])
            near.append((gap, p[fields["id"]], ahead, left, math.hypot(p[fields["vx"]], p[fields["vy"]])))
        near.sort()
        if v["speed"] == 0.0:
            standing += 1
            touched += bool(near) and near[0][0] <= 0.0
        behaviours = {pid: b for pid, b in decision.get("behaviours", [])}
        bounds = {a: lower for a, lower, _ in decision.get("bounds", [])}
        gap = wall_gap(v, walls, half_length, half_width)
        flags = "".join(f" {k}" for k, key in (("override", "safety_override"), ("hold", "keep_clear_hold")) if decision.get(key))
        people = "; ".join(
            f"{c:+.2f} #{pid} ({a:+.1f},{l:+.1f}) {u:.2f}" + (" [" + " ".join(f"{x:.2f}" for x in behaviours[pid]) + "]" if pid in behaviours else "")
            for c, pid, a, l, u in near[: args.nearest])
        print(f"{step['t']:6.1f} ({v['x']:6.2f},{v['y']:6.2f}) v={v['speed']:.2f} {v['action'][:5]:5}"
              + (f" gap={gap:.2f}" if gap is not None else "") + flags
              + " lower A/M/D=" + "/".join(f"{bounds[a]:.0f}" if a in bounds else "-" for a in (0, 1, 2))
              + " | " + people)
    if standing:
        print(f"standstill decisions: {standing}; someone touching: {touched} ({touched / standing:.0%})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
