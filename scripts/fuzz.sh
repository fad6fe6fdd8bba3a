#!/usr/bin/env bash
# Runs a libFuzzer target (tests/fuzz) for a bounded time, after replaying its regression cases.
#   scripts/fuzz.sh TARGET SECONDS      e.g. scripts/fuzz.sh fuzz_scenario 60
#   scripts/fuzz.sh all SECONDS         every target, SECONDS each
# Targets: fuzz_scenario fuzz_agents_csv fuzz_obstacles fuzz_trajectories fuzz_results fuzz_trace
# fuzz_trials_record fuzz_flags.
# Builds the fuzz preset (clang, ASan + UBSan) when needed. The corpus grows in build/fuzz/corpus
# from the committed seeds in tests/fuzz/corpus; a finding is written to build/fuzz/findings and
# fails the run: minimise it, fix the code, and keep it in tests/fuzz/regressions/TARGET/.
# Prints executions, coverage (edges) and features per target.
# PORCA_FUZZ_DEADLINE (seconds since the epoch), when set, is when the whole run must be over: after
# the build, each target gets at most its share of the time left (CI's budget, scripts/test.sh),
# and a target with less than 5 s left is skipped, saying so.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: scripts/fuzz.sh TARGET|all SECONDS}
seconds=${2:?usage: scripts/fuzz.sh TARGET|all SECONDS}
all=(fuzz_scenario fuzz_agents_csv fuzz_obstacles fuzz_trajectories fuzz_results fuzz_trace fuzz_trials_record fuzz_flags)
if [ "$target" = all ]; then targets=("${all[@]}"); else targets=("$target"); fi
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz --target "${targets[@]}"
mkdir -p build/fuzz/findings
status=0
left_targets=${#targets[@]}
for t in "${targets[@]}"; do
  run_seconds=$seconds
  if [ -n "${PORCA_FUZZ_DEADLINE:-}" ]; then
    share=$(( (PORCA_FUZZ_DEADLINE - $(date +%s)) / left_targets - 3 ))   # 3 s: start-up and replays
    [ "$share" -ge "$run_seconds" ] || run_seconds=$share
  fi
  left_targets=$((left_targets - 1))
  if [ "$run_seconds" -lt 5 ]; then
    echo "fuzz: $t: skipped (the deadline leaves ${run_seconds} s)"
    continue
  fi
  bin=build/fuzz/tests/fuzz/$t
  corpus=build/fuzz/corpus/$t
  mkdir -p "$corpus"
  cp -n tests/fuzz/corpus/$t/* "$corpus"/ 2>/dev/null || true
  if [ -d tests/fuzz/regressions/$t ] && [ -n "$(ls -A tests/fuzz/regressions/$t)" ]; then
    "$bin" -runs=0 tests/fuzz/regressions/$t > /dev/null 2>&1 || { echo "fuzz: $t: a regression case fails again"; status=1; continue; }
  fi
  log=build/fuzz/$t.log
  if ! "$bin" -max_total_time="$run_seconds" -timeout=20 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix=build/fuzz/findings/$t- "$corpus" > "$log" 2>&1; then
    echo "fuzz: $t: FINDING (see $log and build/fuzz/findings/)"
    grep -m5 -E "ERROR|SUMMARY|Test unit written" "$log" || true
    status=1
  fi
  execs=$(grep -o "stat::number_of_executed_units: [0-9]*" "$log" | awk '{print $2}')
  cov=$(grep -E "^#[0-9]+" "$log" | tail -1 | grep -o "cov: [0-9]*" | awk '{print $2}')
  ft=$(grep -E "^#[0-9]+" "$log" | tail -1 | grep -o "ft: [0-9]*" | awk '{print $2}')
  echo "fuzz: $t: ${execs:-0} executions in ${run_seconds} s, coverage ${cov:-?} edges, ${ft:-?} features, corpus $(ls "$corpus" | wc -l)"
done
exit $status
