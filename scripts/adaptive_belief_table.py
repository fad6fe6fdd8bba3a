#!/usr/bin/env python3
"""The adaptive belief's behaviour inference per scenario and world (docs/PROTOCOL_ADAPTIVE.md,
target 6), as a markdown table, from `porca belief-eval` outputs named SCENARIO_WORLD.json.

  adaptive_belief_table.py DIR"""
import glob, json, os, sys


def pct(rate):
    return "-" if rate["value"] is None else f"{100 * rate['value']:.0f} % of {rate['of']}"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    print("| scenario | world | true behaviour | reach P > 0.9: everyone | median s | met the vehicle (3 m) | median s | P(true) at 2 / 4 / 8 s |")
    print("|---|---|---|---|---|---|---|---|")
    for path in sorted(glob.glob(os.path.join(sys.argv[1], "*.json"))):
        r = json.load(open(path))
        b = r["behaviours"]
        e, m = b["reach_p90"]["everyone"], b["reach_p90"]["met_vehicle"]
        p = " / ".join("-" if h["p_true"]["value"] is None else f"{h['p_true']['value']:.2f}" for h in b["horizons"])
        med = lambda x: "-" if x["seconds_median"] is None else f"{x['seconds_median']:.1f}"
        print(f"| {r['scenario']} | {b['world_model']} | {b['truth']} | {pct(e['reached'])} | {med(e)} | "
              f"{pct(m['reached'])} | {med(m)} | {p} |")


if __name__ == "__main__":
    main()
