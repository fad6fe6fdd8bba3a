#!/usr/bin/env python3
"""Plots a benchmark summary (summary.json of porca bench or porca.bench) with matplotlib: success
rate, collision rate and travel time per scenario, one bar per planner, with the 95 % intervals
the summary carries.

    python3 examples/python/plot_summary.py runs/vo-speed [-o runs/vo-speed/summary.png]
"""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")  # files, no display
import matplotlib.pyplot as plt  # noqa: E402

METRICS = [("success_rate", "success rate"), ("collision_rate", "collision rate"),
           ("travel_time_s", "travel time (s), successful trials")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run", help="a directory with summary.json")
    parser.add_argument("-o", "--out", help="the image (default RUN/summary.png)")
    args = parser.parse_args()
    with open(os.path.join(args.run, "summary.json"), encoding="utf-8") as f:
        rows = json.load(f)["rows"]
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    planners = list(dict.fromkeys(r["planner"] for r in rows))
    fig, axes = plt.subplots(1, len(METRICS), figsize=(5 * len(METRICS), 4))
    width = 0.8 / len(planners)
    for ax, (key, title) in zip(axes, METRICS):
        for k, planner in enumerate(planners):
            xs, values, low, high = [], [], [], []
            for i, scenario in enumerate(scenarios):
                row = next((r for r in rows if r["scenario"] == scenario and r["planner"] == planner), None)
                if row is None or row.get(key) is None:
                    continue
                m = row[key]
                if m["value"] is None:  # nothing counted (a travel time without a success)
                    continue
                xs.append(i + (k - (len(planners) - 1) / 2) * width)
                values.append(m["value"])
                low.append(max(m["value"] - m["ci95"][0], 0.0))
                high.append(max(m["ci95"][1] - m["value"], 0.0))
            ax.bar(xs, values, width, yerr=[low, high], capsize=3, label=planner)
        ax.set_xticks(range(len(scenarios)), scenarios, rotation=15)
        ax.set_title(title)
    axes[0].legend()
    fig.tight_layout()
    out = args.out or os.path.join(args.run, "summary.png")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
