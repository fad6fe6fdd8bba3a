#!/usr/bin/env python3
"""Checks that bench directories hold the same results as a reference, trial by trial (and, with
--summary, summary row by row), timing fields aside: what "the same numbers at any thread
count, rank count and shard split" means. Exit 1 naming the first directory that differs.

    scripts/same_trials.py [--summary] REF DIR [DIR ...]
    scripts/same_trials.py --shared REF DIR

--shared compares only the trials both hold (a run under way against a finished one), and only
the planner statistics both report (a newer binary may add one); it prints per scenario how
many are shared and equal, and the first that differs.
"""
import json
import sys

TIMING = {"planning_ms", "wall_time_s", "realtime_factor", "timeouts"}
SUMMARY_TIMING = {"planning_ms", "realtime_factor"}


def trials(d):
    """{(scenario, planner, trial): the trial's line without its timing fields}."""
    return {(j["scenario"], j["planner"], j["trial"]): {k: v for k, v in j.items() if k not in TIMING}
            for j in map(json.loads, open(d + "/trials.jsonl"))}


def summary(d):
    return [{k: v for k, v in r.items() if k not in SUMMARY_TIMING} for r in json.load(open(d + "/summary.json"))["rows"]]


def shared(ref, d):
    a, b = trials(ref), trials(d)
    keys = sorted(set(a) & set(b))
    differing = 0
    for scenario in sorted({k[0] for k in keys}):
        mine = [k for k in keys if k[0] == scenario]
        first = None
        equal = 0
        for k in mine:
            x, y = dict(a[k]), dict(b[k])
            sx, sy = x.pop("planner_stats", {}), y.pop("planner_stats", {})
            both = set(sx) & set(sy)
            fields = [f for f in sorted(set(x) | set(y)) if x.get(f) != y.get(f)]
            fields += [f"planner_stats.{f}" for f in sorted(both) if sx[f] != sy[f]]
            if fields:
                first = first or f"; first: {k[1]} trial {k[2]}: {', '.join(fields[:5])}"
            else:
                equal += 1
        differing += len(mine) - equal
        print(f"same_trials: {scenario}: {len(mine)} shared trials, {equal} equal{first or ''}")
    return 1 if differing or not keys else 0


def main(argv):
    if argv[:1] == ["--shared"] and len(argv) == 3:
        return shared(argv[1], argv[2])
    with_summary = "--summary" in argv
    dirs = [a for a in argv if a != "--summary"]
    if len(dirs) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    ref = dirs[0]
    want = trials(ref)
    for d in dirs[1:]:
        if trials(d) != want:
            print(f"same_trials: {d}: trials differ from {ref}", file=sys.stderr)
            return 1
        if with_summary and summary(d) != summary(ref):
            print(f"same_trials: {d}: summary differs from {ref}", file=sys.stderr)
            return 1
    print(f"same_trials: {len(dirs) - 1} run(s), {len(want)} trials each, identical to {ref}"
          + (" (trials and summary)" if with_summary else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
