// The benchmark: every scenario against every planner, many trials each, in parallel across
// trials (OpenMP), resumable, writing trials.jsonl, summary.json/.csv and manifest.json
// (docs/METRICS.md). The same numbers at any thread count: a trial depends only on (scenario,
// planner, parameters, trial seed), and the summary is computed in trial order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace porca::bench {

/// Bounds of the job list and of the thread team (larger values would only build an endless
/// job list or crash the OpenMP runtime).
inline constexpr long long kMaxTrials = 100000;
inline constexpr int kMaxThreads = 1024;

struct BenchConfig {
  std::vector<std::string> scenarios = {"all"};  ///< Names (scenarios/NAME.json), paths, or "all".
  std::vector<std::string> planners = {"all"};   ///< Planner names or "all".
  long long trials = 300;                        ///< Per scenario and planner, >= 1.
  int threads = 0;                               ///< 0: every core.
  std::uint64_t seed = 1;                        ///< Base seed.
  std::string out = "runs/bench";
  bool resume = false;
  std::vector<std::string> params;               ///< PLANNER.NAME=VALUE.
  /// Scenario fields FIELD=VALUE applied to every scenario before validation (sim/scenario_settings.h).
  std::vector<std::string> set;
  bool progress = true;
  /// For sweeps: a label written into the manifest and each trial line.
  nlohmann::json extra = nlohmann::json::object();
};

/// Runs (or resumes) a benchmark; returns the summary. Throws InputError for bad input before
/// anything is written.
nlohmann::json run_bench(const BenchConfig& config);

/// git describe of the source tree, or "unknown".
std::string source_version();

}  // namespace porca::bench
