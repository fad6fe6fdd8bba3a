#!/usr/bin/env python3
"""The robustness table (docs/ROBUSTNESS.md) from the runs of scripts/robustness.sh.

  make_robustness.py RUNS OUT [NOTES DOC]

Writes OUT/summary.json and OUT/summary.csv: one row per (scenario, world_model, planner).
Synthetic scenarios: the bench's own summary rows (docs/METRICS.md) with world_model beside
scenario and planner. Recorded clips: one row per data set (dut_clips, citr_clips), crowd
(world_model "replay", "reactive-social-force", "reactive-porca") and planner, pooled over its
clips' trials: rates with Wilson 95% intervals, travel time and time relative to the recorded
human driver on the same clip (ours / human, arrivals only) with t intervals of the mean, and the
rate of trials with a contact with another recorded vehicle.

With NOTES and DOC: DOC is NOTES with the line "<!-- tables -->" replaced by the tables and the
claim checks made from OUT's rows (docs/ROBUSTNESS.md from scripts/robustness_notes.md)."""
import csv, functools, json, math, os, sys

Z = 1.959963984540054


def wilson(k, n):
    if n == 0:
        return {"value": None, "ci95": [None, None], "count": k, "of": n}
    p = k / n
    d = 1 + Z * Z / n
    c = (p + Z * Z / (2 * n)) / d
    h = Z * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n)) / d
    return {"value": p, "ci95": [max(0.0, c - h), min(1.0, c + h)], "count": k, "of": n}


T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228,
        15: 2.131, 20: 2.086, 30: 2.042, 60: 2.000, 120: 1.980}


def t975(df):
    keys = sorted(T975)
    for k in keys:
        if df <= k:
            return T975[k]
    return Z


def mean_ci(xs):
    n = len(xs)
    if n == 0:
        return {"value": None, "ci95": [None, None], "n": 0}
    m = sum(xs) / n
    if n == 1:
        return {"value": m, "ci95": [m, m], "n": 1}
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    h = t975(n - 1) * sd / math.sqrt(n)
    return {"value": m, "ci95": [m - h, m + h], "n": n}


def median(xs):
    s = sorted(xs)
    n = len(s)
    return None if n == 0 else (s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2]))


def clip_rows(path, dataset, world):
    by_planner = {}
    with open(os.path.join(path, "trials.jsonl")) as f:
        for line in f:
            t = json.loads(line)
            by_planner.setdefault(t["planner"], []).append(t)
    order = json.load(open(os.path.join(path, "manifest.json")))["config"]["planners"]
    rows = []
    for planner in order:
        ts = by_planner.get(planner, [])
        arrived = [t for t in ts if t["reached_goal"]]
        rows.append({
            "scenario": dataset, "world_model": world, "planner": planner, "trials": len(ts),
            "clips": len({t["scenario"] for t in ts}),
            "success_rate": wilson(len(arrived), len(ts)),
            "collision_rate": wilson(sum(1 for t in arrived if t["collided"]), len(arrived)),
            "collision_rate_all_trials": wilson(sum(1 for t in ts if t["collided"]), len(ts)),
            "contact_rate": wilson(sum(1 for t in ts if t["contacts"] > 0), len(ts)),
            "vehicle_contact_rate": wilson(sum(1 for t in ts if t["vehicle_contacts"] > 0), len(ts)),
            "travel_time_s": mean_ci([t["travel_time_s"] for t in arrived]),
            "human_travel_time_s": mean_ci([t["human_travel_time_s"] for t in arrived]),
            "time_vs_human": dict(mean_ci([t["time_vs_human"] for t in arrived]),
                                  median=median([t["time_vs_human"] for t in arrived])),
            "min_clearance_m": {"median": median([t["min_clearance_m"] for t in ts if t["min_clearance_m"] is not None])},
            "version": json.load(open(os.path.join(path, "manifest.json")))["version"],
            "run": path,
        })
    return rows


def main():
    runs, out = sys.argv[1], sys.argv[2]
    rows = []
    # Each world's run, and beside it the adaptive planner's (scripts/robustness_adaptive.sh).
    for tag in ["", ADAPTIVE_TAG]:
        for world in WORLDS:
            d = os.path.join(runs, tag + RUN_OF.get(world, world))
            if not os.path.exists(os.path.join(d, "summary.json")):
                continue  # e.g. a run made before the protocol added this world
            s = json.load(open(os.path.join(d, "summary.json")))
            version = json.load(open(os.path.join(d, "manifest.json")))["version"]
            for r in s["rows"]:
                rows.append(dict(r, world_model=world, version=version, run=d))
    # The matched-model control: POMDP-PORCA planning with the world's own model (an oracle).
    for world in ["orca", "social-force"]:
        d = os.path.join(runs, f"matched_{world}")
        if os.path.exists(os.path.join(d, "summary.json")):
            version = json.load(open(os.path.join(d, "manifest.json")))["version"]
            for r in json.load(open(os.path.join(d, "summary.json")))["rows"]:
                rows.append(dict(r, world_model=world, planner=ORACLE, version=version, run=d))
    for tag in ["", ADAPTIVE_TAG]:
        for world in ["replay", "reactive-social-force", "reactive-porca"]:
            for dataset in ["dut", "citr"]:
                d = os.path.join(runs, f"{tag}{world}_{dataset}")
                if os.path.exists(os.path.join(d, "trials.jsonl")):
                    rows.extend(clip_rows(d, f"{dataset}_clips", world))
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "summary.json.tmp"), "w") as f:
        json.dump({"rows": rows}, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(os.path.join(out, "summary.json.tmp"), os.path.join(out, "summary.json"))
    cols = ["scenario", "world_model", "planner", "trials", "success_rate", "success_lo", "success_hi",
            "collision_rate", "collision_lo", "collision_hi", "travel_time_s", "time_vs_human", "vehicle_contact_rate"]
    with open(os.path.join(out, "summary.csv.tmp"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow([r["scenario"], r["world_model"], r["planner"], r["trials"],
                        r["success_rate"]["value"], *r["success_rate"]["ci95"],
                        r["collision_rate"]["value"], *r["collision_rate"]["ci95"],
                        r["travel_time_s"]["value"],
                        r.get("time_vs_human", {}).get("value", ""),
                        r.get("vehicle_contact_rate", {}).get("value", "")])
    os.replace(os.path.join(out, "summary.csv.tmp"), os.path.join(out, "summary.csv"))
    if len(sys.argv) > 4:
        notes, doc = sys.argv[3], sys.argv[4]
        text = open(notes).read()
        generated = tables(rows) + "\n### The paper's claims, world by world\n\n" + claims(rows) + "\n"
        if any(r["planner"] == ADAPTIVE for r in rows):
            generated += "\n### The adaptive planner's targets (docs/PROTOCOL_ADAPTIVE.md)\n\n" + adaptive_claims(rows) + "\n"
        text = text.replace("<!-- tables -->", "<!-- generated by scripts/make_robustness.py -->\n" + generated)
        with open(doc + ".tmp", "w") as f:
            f.write(text)
        os.replace(doc + ".tmp", doc)


ORACLE = "pomdp-porca (told the world's model)"
ADAPTIVE = "pomdp-adaptive"
ADAPTIVE_TAG = "adaptive_"  # its run directories: runs/robustness/adaptive_<world>
PLANNERS = ["const-speed", "reactive", "dynamic-hybrid-astar", "pomdp-pref-vel", "pomdp-porca", ADAPTIVE, ORACLE]
SCENARIOS = ["stationary_crowd", "oncoming_crowd", "plaza_150"]
WORLDS = ["porca", "orca", "social-force", "social-force, 1/9 s"]
RUN_OF = {"social-force, 1/9 s": "social-force_substeps3"}  # the run directory of a world
CLIP_WORLDS = ["replay", "reactive-social-force", "reactive-porca"]


def rate(m):
    if m["value"] is None:
        return "-"
    return f"{m['value']:.3f} [{m['ci95'][0]:.3f}, {m['ci95'][1]:.3f}]"


def num(m, d=1):
    return "-" if m["value"] is None else f"{m['value']:.{d}f}"


def find(rows, scenario, world, planner):
    for r in rows:
        if r["scenario"] == scenario and r["world_model"] == world and r["planner"] == planner:
            return r
    return None


def compare(a, b, key, lower_is_better=True):
    """'holds' when a is better than b with disjoint 95% intervals, 'reversed' when worse with
    disjoint intervals, else 'tie' (the intervals overlap)."""
    if a is None or b is None or a[key]["value"] is None or b[key]["value"] is None:
        return "n/a"
    (alo, ahi), (blo, bhi) = a[key]["ci95"], b[key]["ci95"]
    better = ahi < blo if lower_is_better else alo > bhi
    worse = alo > bhi if lower_is_better else ahi < blo
    return "holds" if better else ("reversed" if worse else "tie")


def tables(rows):
    out = []
    for sc in SCENARIOS:
        out.append(f"### {sc}\n")
        out.append("| planner | " + " | ".join(f"{w}: success / collision rate [95%] / travel s" for w in WORLDS) + " |")
        out.append("|---|" + "---|" * len(WORLDS))
        for pl in PLANNERS:
            cells = []
            for w in WORLDS:
                r = find(rows, sc, w, pl)
                if r is None and pl == ORACLE and w == "porca":
                    r = find(rows, sc, w, "pomdp-porca")  # in the PORCA world the planner is told its model
                cells.append("-" if r is None else f"{r['success_rate']['value']:.2f} / {rate(r['collision_rate'])} / {num(r['travel_time_s'])}")
            out.append(f"| {pl} | " + " | ".join(cells) + " |")
        out.append("")
    for ds in ["dut_clips", "citr_clips"]:
        present = [w for w in CLIP_WORLDS if any(r["scenario"] == ds and r["world_model"] == w for r in rows)]
        if not present:
            continue
        n = {w: next(r for r in rows if r["scenario"] == ds and r["world_model"] == w) for w in present}
        out.append(f"### {ds.split('_')[0].upper()} clips\n")
        out.append("Trials per planner: " + ", ".join(f"{w} {n[w]['trials']} ({n[w]['clips']} clips)" for w in present) + ".\n")
        out.append("| planner | crowd | success | collision rate [95%] | contact rate | time vs human: median, mean [95%] | vehicle-contact rate |")
        out.append("|---|---|---|---|---|---|---|")
        for pl in PLANNERS:
            for w in present:
                r = find(rows, ds, w, pl)
                if r is None:
                    continue
                tv = r["time_vs_human"]
                tvs = "-" if tv["value"] is None else f"{tv['median']:.2f}, {tv['value']:.2f} [{tv['ci95'][0]:.2f}, {tv['ci95'][1]:.2f}]"
                out.append(f"| {pl} | {w} | {r['success_rate']['value']:.3f} | {rate(r['collision_rate'])} | "
                           f"{r['contact_rate']['value']:.3f} | {tvs} | {r['vehicle_contact_rate']['value']:.3f} |")
        out.append("")
    return "\n".join(out)


def claims(rows):
    """The paper's comparative claims (its §VI-C), checked in every world: POMDP-PORCA collides less
    than the planners that do not model interaction, and is faster than the other POMDP planner and
    the reactive one, with the same success."""
    out = ["| world | scenario | claim | result |", "|---|---|---|---|"]
    worlds = [(w, sc) for w in WORLDS for sc in SCENARIOS if find(rows, sc, w, "pomdp-porca")] + \
             [(w, ds) for w in CLIP_WORLDS for ds in ["dut_clips", "citr_clips"] if find(rows, ds, w, "pomdp-porca")]
    for w, sc in worlds:
        us = find(rows, sc, w, "pomdp-porca")
        for other in ["const-speed", "dynamic-hybrid-astar"]:
            out.append(f"| {w} | {sc} | collision rate (all trials) below {other} | "
                       f"{compare(us, find(rows, sc, w, other), 'collision_rate_all_trials')} |")
        for other in ["pomdp-pref-vel", "reactive"]:
            key = "travel_time_s"
            out.append(f"| {w} | {sc} | travel time below {other} | {compare(us, find(rows, sc, w, other), key)} |")
        out.append(f"| {w} | {sc} | success not below pomdp-pref-vel | "
                   f"{ {'reversed': 'reversed', 'holds': 'holds', 'tie': 'holds (tie)', 'n/a': 'n/a'}[compare(us, find(rows, sc, w, 'pomdp-pref-vel'), 'success_rate', False)] } |")
    return "\n".join(out)


def arrivals(row, planner):
    """{(scenario, trial): travel time} of `planner`'s arrivals in the run behind `row`."""
    return run_arrivals(row["run"], planner)


@functools.lru_cache(maxsize=None)
def run_arrivals(run, planner):
    """A run's trials file is read once per planner, whatever the cells that pair with it."""
    out = {}
    with open(os.path.join(run, "trials.jsonl")) as f:
        for line in f:
            t = json.loads(line)
            if t["planner"] == planner and t["reached_goal"]:
                out[(t["scenario"], t["trial"])] = t["travel_time_s"]
    return out


def paired_ratio(us, them, their_planner):
    """The adaptive planner's mean travel time over `them`'s on the trials both arrived in, with a
    95 % t interval (the paired differences' mean over their mean), and the count of such trials."""
    a, b = arrivals(us, ADAPTIVE), arrivals(them, their_planner)
    shared = sorted(set(a) & set(b))
    if len(shared) < 2:
        return None
    base = sum(b[k] for k in shared) / len(shared)
    d = mean_ci([a[k] - b[k] for k in shared])
    return {"value": 1 + d["value"] / base, "ci95": [1 + x / base for x in d["ci95"]], "n": len(shared)}


def adaptive_claims(rows):
    """Issue 36's targets, cell by cell (docs/PROTOCOL_ADAPTIVE.md fixes the rules): collision rate
    over all trials <= 0.01 and success >= 0.95 on the point estimates; mean travel time within 15 %
    of the oracle's (POMDP-PORCA told the world's model) and, in the PORCA world, within 10 % of
    POMDP-PORCA's, on the trials both arrived in."""
    out = ["| world | scenario | trials | success >= 0.95 | collisions (all trials) <= 0.01 | "
           "travel vs oracle <= 1.15 [95%] | travel vs pomdp-porca <= 1.10 [95%] |", "|---|---|---|---|---|---|---|"]
    cells = [(w, sc) for w in WORLDS for sc in SCENARIOS] + [(w, ds) for w in CLIP_WORLDS for ds in ["dut_clips", "citr_clips"]]
    def verdict(ok):
        return "holds" if ok else "fails"
    def ratio_cell(r, limit):
        if r is None:
            return "n/a"
        return f"{verdict(r['value'] <= limit)}: {r['value']:.3f} [{r['ci95'][0]:.3f}, {r['ci95'][1]:.3f}], n {r['n']}"
    for w, sc in cells:
        us = find(rows, sc, w, ADAPTIVE)
        if us is None:
            continue
        s, c = us["success_rate"], us["collision_rate_all_trials"]
        oracle = find(rows, sc, w, ORACLE) or (find(rows, sc, w, "pomdp-porca") if w in ("porca", "reactive-porca") else None)
        vs_oracle = None
        if oracle is not None and "run" in oracle:
            vs_oracle = paired_ratio(us, oracle, "pomdp-porca")
        porca = find(rows, sc, w, "pomdp-porca")
        vs_porca = paired_ratio(us, porca, "pomdp-porca") if w == "porca" and porca is not None else None
        out.append(f"| {w} | {sc} | {us['trials'] if 'trials' in us else s['of']} | {verdict(s['value'] >= 0.95)}: {s['value']:.3f} | "
                   f"{verdict(c['value'] <= 0.01)}: {rate(c)} | {ratio_cell(vs_oracle, 1.15)} | "
                   f"{ratio_cell(vs_porca, 1.10) if w == 'porca' else '-'} |")
    return "\n".join(out)


if __name__ == "__main__":
    main()
