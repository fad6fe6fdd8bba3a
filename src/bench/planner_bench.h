// Decision speed on recorded situations (`porca planner-bench`): the observation sequences of
// trials driven by Const-Speed at the scenario's default speed are recorded once per seed (so
// they do not change when the planner under test changes), then fed in order to a fresh planner,
// timing each decide() call alone. The planner keeps its state (the belief) as in a trial; its
// actions are not applied. docs/PERFORMANCE.md reports the figures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planners/registry.h"

namespace porca::bench {

struct PlannerBenchConfig {
  std::string scenario;
  std::string planner = planners::kPaperPlanner;
  std::vector<std::uint64_t> seeds = {1, 2, 3, 4, 5};  ///< Trial seeds, each recorded once.
  long long decisions = 0;                             ///< Per seed, 0 = every one recorded.
  std::vector<std::string> params;                     ///< PLANNER.NAME=VALUE.
  std::vector<std::string> set;                        ///< Scenario fields FIELD=VALUE, as `porca bench --set`.
  int repeats = 1;  ///< Each sequence is fed this many times (fresh planners); all are timed.
  /// The planner that drives the recorded trials (its own parameters from `params`).
  std::string driver = planners::kRecordingPlanner;
};

/// {"scenario", "planner", "seeds", "params", "set", "crowd_model" (after the settings), "decisions", "ms": {median, p95, p99, max, mean},
///  "trials_per_decision", "reference_ms", "ratio_to_reference", "machine"}.
nlohmann::json bench_planner(const PlannerBenchConfig& config);

/// Wall time (ms, median of 5) of a fixed workload of our own that never changes with the
/// planners (sorting, square roots and a small dense solve): the yardstick CI divides decision
/// times by, so that a check on a slower machine does not fail for the machine.
double reference_workload_ms();

/// Parses "1-5,8,10-12" into seeds; throws InputError naming `flag`.
std::vector<std::uint64_t> parse_seed_list(const std::string& text, const std::string& flag);

}  // namespace porca::bench
