#!/usr/bin/env python3
"""Speed-up of the benchmark beyond one machine, on paper: from a finished run's trials.jsonl
(each trial's wall time), the makespan of porca's dynamic queue (rank 0 hands the next job to
whichever worker asks first: list scheduling in plan order) and of static slices (job i on worker
i mod W, as --shard does) for 1 to 1024 workers, with the matched Const-Speed phase after a
barrier, as porca runs it. Writes docs/img/scaling.svg and prints a Markdown table.

    scripts/scaling.py [results/table2/trials.jsonl] [--per-job-ms 1.5]

--per-job-ms: the master's cost per job (the measured hand-out time), added per job on the
dynamic queue's critical path when the master is the bottleneck.
"""
import heapq
import json
import sys

PLANNER_ORDER = ["const-speed", "reactive", "dynamic-hybrid-astar", "pomdp-pref-vel", "pomdp-porca"]


def load(path):
    jobs = []
    for line in open(path):
        j = json.loads(line)
        jobs.append(j)
    # Plan order: scenario (as listed), planner (table order), trial.
    scen = sorted({j["scenario"] for j in jobs})
    key = lambda j: (scen.index(j["scenario"]), PLANNER_ORDER.index(j["planner"]), j["trial"])
    jobs.sort(key=key)
    # porca hands out the POMDP planners' jobs first (they are the long ones), in plan order otherwise.
    first = {"pomdp-porca": 0, "pomdp-pref-vel": 1}
    queue = sorted((j for j in jobs if j["planner"] != "const-speed"), key=lambda j: first.get(j["planner"], 2))
    phase0 = [j["wall_time_s"] for j in queue]
    phase0_plan = [j["wall_time_s"] for j in jobs if j["planner"] != "const-speed"]
    phase1 = [j["wall_time_s"] for j in jobs if j["planner"] == "const-speed"]
    return phase0, phase0_plan, phase1


def dynamic(times, workers, per_job):
    free = [0.0] * workers
    master = 0.0  # the master hands out one job at a time
    for t in times:
        start = heapq.heappop(free)
        master = max(master, start) + per_job
        heapq.heappush(free, master + t)
    return max(free)


def static(times, workers):
    load = [0.0] * workers
    for i, t in enumerate(times):
        load[i % workers] += t
    return max(load)


def main(argv):
    path = "results/table2/trials.jsonl"
    per_job = 1.5e-3
    i = 0
    while i < len(argv):
        if argv[i] == "--per-job-ms":
            per_job = float(argv[i + 1]) / 1000
            i += 2
        else:
            path = argv[i]
            i += 1
    p0, p0_plan, p1 = load(path)
    total = sum(p0) + sum(p1)
    rows = []
    for w in [1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024]:
        d = dynamic(p0, w, per_job) + dynamic(p1, w, per_job)
        s = static(p0_plan, w) + static(p1, w)
        dp = dynamic(p0_plan, w, per_job) + dynamic(p1, w, per_job)
        rows.append((w, total / d, total / s, d, s, total / dp))
    print(f"{len(p0) + len(p1)} trials, {total / 3600:.2f} h of trial wall time in all; longest trial {max(p0 + p1):.0f} s\n")
    print("| workers | dynamic queue, POMDP jobs first: speed-up | makespan | dynamic queue in plan order: speed-up | static slices (--shard): speed-up | makespan |")
    print("|---|---|---|---|---|---|")
    for w, sd, ss, d, s, sp in rows:
        print(f"| {w} | {sd:.1f} | {d / 60:.1f} min | {sp:.1f} | {ss:.1f} | {s / 60:.1f} min |")
    # SVG: speed-up against workers, log-log.
    import math
    W, H, L, B, T = 640, 400, 60, 50, 30
    xs = lambda w: L + (W - L - 20) * math.log2(w) / 10
    ys = lambda v: H - B - (H - B - T) * math.log2(max(v, 1)) / 10
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="11">',
           '<rect width="100%" height="100%" fill="white"/>',
           f'<text x="{L}" y="20" font-size="14">Benchmark speed-up against workers ({len(p0) + len(p1)} trials)</text>']
    for k in range(0, 11):
        svg.append(f'<line x1="{xs(2**k)}" x2="{xs(2**k)}" y1="{T}" y2="{H - B}" stroke="#eee"/>'
                   f'<text x="{xs(2**k)}" y="{H - B + 15}" text-anchor="middle">{2**k}</text>')
        svg.append(f'<line x1="{L}" x2="{W - 20}" y1="{ys(2**k)}" y2="{ys(2**k)}" stroke="#eee"/>'
                   f'<text x="{L - 5}" y="{ys(2**k) + 4}" text-anchor="end">{2**k}</text>')
    for idx, (name, color) in enumerate([("ideal", "#bbb"), ("dynamic queue", "#1f77b4"), ("static slices", "#d62728")]):
        if idx == 0:
            pts = " ".join(f"{xs(w)},{ys(w)}" for w, *_ in rows)
        else:
            pts = " ".join(f"{xs(w)},{ys(r[idx])}" for w, *r in rows)
        svg.append(f'<polyline fill="none" stroke="{color}" stroke-width="2" points="{pts}"/>')
        svg.append(f'<rect x="{L + 10 + 120 * idx}" y="{T + 5}" width="10" height="10" fill="{color}"/>'
                   f'<text x="{L + 24 + 120 * idx}" y="{T + 14}">{name}</text>')
    svg.append(f'<text x="{(W + L) / 2}" y="{H - 12}" text-anchor="middle">workers</text></svg>')
    with open("docs/img/scaling.svg", "w") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
