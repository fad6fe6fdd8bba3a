#!/usr/bin/env python3
"""Two bench directories side by side: for every (scenario, planner) row in both, success,
collision rate, travel time and accel+decel with their 95 % intervals (from summary.json), whether
each interval overlaps its twin, and how many trials (same index, so the same seed when both runs
used the same base seed) ended alike in outcome and travel time. A markdown table on stdout;
exit 1 when an interval does not overlap (the difference then needs explaining), 2 on bad input.

    scripts/compare_bench.py A_DIR A_LABEL B_DIR B_LABEL
"""
import json
import sys

METRICS = [("success", "success_rate", 3), ("collision rate", "collision_rate", 3),
           ("travel time s", "travel_time_s", 2), ("accel+decel", "accel_decel", 1)]


def load(d):
    try:
        rows = json.load(open(d + "/summary.json"))["rows"]
        trials = [json.loads(line) for line in open(d + "/trials.jsonl")]
    except (OSError, ValueError, KeyError) as e:
        print(f"compare_bench.py: {d}: not a finished bench directory ({e})", file=sys.stderr)
        sys.exit(2)
    return {(r["scenario"], r["planner"]): r for r in rows}, trials


def cell(m, digits):
    if m is None or m.get("value") is None:
        return "-"
    lo, hi = m["ci95"]
    return f"{m['value']:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


def overlaps(a, b):
    if a is None or b is None or a.get("value") is None or b.get("value") is None:
        return True
    return a["ci95"][0] <= b["ci95"][1] and b["ci95"][0] <= a["ci95"][1]


def outcome(t):
    return (t["reached_goal"], t["collided"], round(t["travel_time_s"] or 0.0, 6))


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    (a_dir, a_label, b_dir, b_label) = argv
    a_rows, a_trials = load(a_dir)
    b_rows, b_trials = load(b_dir)
    b_by_key = {(t["scenario"], t["planner"], t["trial"]): t for t in b_trials}
    print("| scenario | planner | run | " + " | ".join(name for name, _, _ in METRICS) + " | same trials |")
    print("|---|---|---|" + "---|" * (len(METRICS) + 1))
    apart = []
    for key, ra in a_rows.items():
        rb = b_rows.get(key)
        if rb is None:
            continue
        pairs = [(t, b_by_key.get((t["scenario"], t["planner"], t["trial"]))) for t in a_trials
                 if (t["scenario"], t["planner"]) == key]
        pairs = [(x, y) for x, y in pairs if y is not None]
        same = sum(1 for x, y in pairs if outcome(x) == outcome(y))
        for label, r, tail in ((a_label, ra, ""), (b_label, rb, f"{same} of {len(pairs)}")):
            cells = [cell(r.get(field), digits) for _, field, digits in METRICS]
            print(f"| {key[0]} | {key[1]} | {label} | " + " | ".join(cells) + f" | {tail} |")
        for name, field, _ in METRICS:
            if not overlaps(ra.get(field), rb.get(field)):
                apart.append(f"{key[0]} {key[1]}: {name}")
    if apart:
        print("\nIntervals apart: " + "; ".join(apart))
        return 1
    print("\nEvery interval overlaps its twin.")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
