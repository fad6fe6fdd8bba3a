#!/usr/bin/env bash
# The crowd step beside the reference ORCA library (RVO2), measured in one run, interleaved, on
# the reference library's Circle example (N agents on a ring, each to its antipode; radius 1.5 m,
# max speed 2 m/s, neighbour distance 15 m, 10 neighbours, horizons 10 s, 0.25 s steps; the ring's
# radius 0.8 N m keeps the density, as `porca crowd-bench` does).
#
#   scripts/rvo2_side_by_side.sh RVO2_SOURCE_DIR [PORCA] [--n 1000,5000] [--steps 100] [--rounds 5]
#
# RVO2_SOURCE_DIR: a checkout of the reference library (github.com/snape/RVO2). Its sources are
# compiled here in a scratch directory with -O3 and link-time optimisation, with a timing driver this script
# writes (the library's public API only); nothing of it enters this repository. Prints, per N,
# the median ns per agent-step of RVO2, of porca's ORCA and of porca's PORCA, and the ratios
# (below 1: porca faster). One thread each (docs/PERFORMANCE.md).
set -euo pipefail
src="${1:?usage: scripts/rvo2_side_by_side.sh RVO2_SOURCE_DIR [PORCA] [--n LIST] [--steps S] [--rounds R]}"
shift
porca="build/release/apps/porca"
if [ $# -gt 0 ] && [ "${1:0:2}" != "--" ]; then porca="$1"; shift; fi
ns="1000,5000"; steps=100; rounds=5
while [ $# -gt 0 ]; do
  case "$1" in
    --n) ns="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --rounds) rounds="$2"; shift 2 ;;
    *) echo "rvo2_side_by_side: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -f "$src/src/RVOSimulator.h" ] || { echo "rvo2_side_by_side: $src: not an RVO2 source tree (no src/RVOSimulator.h)" >&2; exit 2; }
[ -x "$porca" ] || { echo "rvo2_side_by_side: $porca: no porca binary (build the release preset)" >&2; exit 2; }
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT

# The library's sources compiled directly (its CMake files want newer CMakes than Debian 12's).
mkdir -p "$work/lib"
for f in "$src"/src/*.cc "$src"/src/*.cpp; do
  [ -f "$f" ] || continue
  g++ -std=c++17 -O3 -flto -DNDEBUG -I "$src/src" -c "$f" -o "$work/lib/$(basename "$f").o"
done
gcc-ar rcs "$work/lib/libRVO.a" "$work"/lib/*.o
lib="$work/lib/libRVO.a"

cat > "$work/circle.cc" <<'CPP'
// Times RVO2 on the Circle example at constant density (the driver of scripts/rvo2_side_by_side.sh).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>
#include "RVO.h"
int main(int argc, char** argv) {
  const int n = std::atoi(argv[1]), steps = std::atoi(argv[2]);
  RVO::RVOSimulator sim;
  sim.setTimeStep(0.25f);
  sim.setAgentDefaults(15.0f, 10, 10.0f, 10.0f, 1.5f, 2.0f);
  std::vector<RVO::Vector2> goals;
  const float ring = 0.8f * static_cast<float>(n);
  for (int i = 0; i < n; ++i) {
    const float a = static_cast<float>(i) * 2.0f * static_cast<float>(M_PI) / static_cast<float>(n);
    sim.addAgent(ring * RVO::Vector2(std::cos(a), std::sin(a)));
    goals.push_back(-sim.getAgentPosition(static_cast<std::size_t>(i)));
  }
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < n; ++i) {
      RVO::Vector2 g = goals[static_cast<std::size_t>(i)] - sim.getAgentPosition(static_cast<std::size_t>(i));
      if (RVO::absSq(g) > 1.0f) g = RVO::normalize(g);
      sim.setAgentPrefVelocity(static_cast<std::size_t>(i), g);
    }
    sim.doStep();
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%.3f\n", s / (static_cast<double>(n) * steps) * 1e9);
}
CPP
g++ -std=c++17 -O3 -flto -DNDEBUG -I "$src/src" "$work/circle.cc" "$lib" -o "$work/circle"

porca_ns() { "$porca" crowd-bench --model "$1" --n "$2" --steps "$steps" --repeats 1 |
  python3 -c 'import json,sys; print(json.load(sys.stdin)["ns_per_agent_step"])'; }
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; $rounds rounds, $steps steps, interleaved"
python3 - "$ns" "$rounds" <<'PY' > "$work/plan.txt"
import sys
for r in range(int(sys.argv[2])):
    for n in sys.argv[1].split(","):
        print(n)
PY
: > "$work/times.txt"
while read -r n; do
  echo "$n rvo2 $("$work/circle" "$n" "$steps")" >> "$work/times.txt"
  echo "$n orca $(porca_ns orca "$n")" >> "$work/times.txt"
  echo "$n porca $(porca_ns porca "$n")" >> "$work/times.txt"
done < "$work/plan.txt"
python3 - "$work/times.txt" <<'PY'
import collections, statistics, sys
t = collections.defaultdict(list)
for line in open(sys.argv[1]):
    n, who, ns = line.split()
    t[(int(n), who)].append(float(ns))
print("N      RVO2 ns/agent-step   porca ORCA   porca PORCA   ORCA/RVO2   PORCA/RVO2   (medians)")
for n in sorted({k[0] for k in t}):
    m = {w: statistics.median(t[(n, w)]) for w in ("rvo2", "orca", "porca")}
    print(f"{n:<6} {m['rvo2']:>18.1f} {m['orca']:>12.1f} {m['porca']:>13.1f} {m['orca'] / m['rvo2']:>11.2f} "
          f"{m['porca'] / m['rvo2']:>12.2f}")
PY
