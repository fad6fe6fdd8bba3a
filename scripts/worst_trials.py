#!/usr/bin/env python3
"""The worst trial of a planner in each scenario of bench runs, and the command that traces it
(docs/PROTOCOL_ADAPTIVE.md: the worst trial of each world is traced and read).

  worst_trials.py PLANNER RUN_DIR [RUN_DIR ...]

Worst, in this order: a collision (the fastest contact first), then a failure to arrive (the
least distance driven first), then the longest travel time. Prints one line per run and scenario:
the trial, why it is the worst, and a `porca run` line with the run's own settings and
parameters that writes its trace (the trial's seed reproduces it exactly)."""
import json, os, shlex, sys


def worst(trials):
    collided = [t for t in trials if t["collided"]]
    if collided:
        t = max(collided, key=lambda t: t["contact_speed_max"] or 0.0)
        return t, f"collided (contact at {t['contact_speed_max'] or 0:.2f} m/s)"
    failed = [t for t in trials if not t["reached_goal"]]
    if failed:
        t = min(failed, key=lambda t: t["distance_m"])
        return t, f"did not arrive ({t['distance_m']:.1f} m driven)"
    t = max(trials, key=lambda t: t["travel_time_s"])
    return t, f"slowest arrival ({t['travel_time_s']:.1f} s)"


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    planner, runs = sys.argv[1], sys.argv[2:]
    for run in runs:
        manifest = json.load(open(os.path.join(run, "manifest.json")))
        config = manifest["config"]
        files = {s["name"]: s["file"] for s in config["scenarios"]}
        by_scenario = {}
        with open(os.path.join(run, "trials.jsonl")) as f:
            for line in f:
                t = json.loads(line)
                if t["planner"] == planner:
                    by_scenario.setdefault(t["scenario"], []).append(t)
        for scenario, trials in sorted(by_scenario.items()):
            t, why = worst(trials)
            args = ["porca", "run", "--scenario", files.get(scenario, scenario), "--planner", planner,
                    "--seed", str(t["seed"])]
            for s in config.get("set", []):
                args += ["--set", s]
            for k, v in config.get("params", {}).items():
                if k.startswith(planner + "."):
                    args += ["--param", f"{k}={v}"]
            trace = f"{os.path.basename(os.path.normpath(run))}_{scenario}_{t['trial']}.json"
            args += ["--trace", trace]
            print(f"{run} {scenario} trial {t['trial']} of {len(trials)}: {why}\n  {shlex.join(args)}")


if __name__ == "__main__":
    main()
