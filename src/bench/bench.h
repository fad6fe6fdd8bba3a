// The benchmark: every scenario against every planner, many trials each, resumable, writing
// trials.jsonl, summary.json/.csv and manifest.json (docs/METRICS.md). In stages: the request is
// resolved into a plan of jobs (bench/plan.h), a runner executes them (threads across trials here,
// or MPI ranks, bench/mpi_runner.h), the store keeps them (bench/store.h), and the summary is
// computed from the store in plan order. The same numbers at any thread, rank or shard count: a
// trial depends only on (scenario, planner, parameters, trial seed).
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
  /// Planner names, "paper" (the paper's five, the default) or "all" (every registered planner).
  std::vector<std::string> planners = {"paper"};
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
  /// "K/N": run only the K-th of N deterministic slices of the jobs (porca merge joins them).
  std::string shard;
  /// Run under MPI (mpirun): rank 0 owns the plan and the store, the others ask it for jobs.
  bool mpi = false;
};

/// Runs (or resumes) a benchmark; returns the summary (null on MPI ranks other than 0, and for a
/// shard: {"shard", "trials"}). Throws InputError for bad input before anything is written.
nlohmann::json run_bench(const BenchConfig& config);

/// Joins shard directories of one plan into `out` (porca merge): checks they are one plan's
/// complete, disjoint shards with no gap, runs the matched Const-Speed trials (they need every
/// shard's POMDP-PORCA speeds) and writes what one process would have written. InputError on
/// any mismatch, before `out` is created. With `resume`, continues an interrupted merge into `out`
/// (the same plan's; what it holds is kept, the rest added or run).
nlohmann::json merge_shards(const std::vector<std::string>& dirs, const std::string& out, bool progress,
                            bool resume = false);

/// git describe of the source tree ("-dirty": uncommitted changes outside results/ and runs/), or
/// "unknown".
std::string source_version();

}  // namespace porca::bench
