// The benchmark's first stage: a request (BenchConfig) resolved into a plan, the list of jobs
// (scenario, planner, trial index; the seed follows from them), validated before anything runs.
// Every runner (threads, MPI ranks, shards) executes jobs of the same plan through run_job(), so
// a trial's record does not depend on who ran it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench.h"
#include "planners/planner_params.h"
#include "planners/trial_setup.h"
#include "sim/scenario.h"
#include "sim/trial.h"

namespace porca::bench {

struct Job {
  std::size_t scenario = 0;  ///< Index into the plan's scenarios.
  std::string planner;
  long long trial = 0;
};

/// The matched Const-Speed speed per scenario name (docs/METRICS.md).
using SpeedTable = std::map<std::string, double>;

class BenchPlan {
 public:
  /// Validates the request (scenarios, planners, parameters, ranges); throws InputError.
  explicit BenchPlan(const BenchConfig& config);

  /// The resolved request: what a resume, a merge or another rank must match.
  const nlohmann::json& config() const { return config_; }
  /// A short hash of config(): the plan's identity in manifests.
  const std::string& request_hash() const { return hash_; }

  const std::vector<sim::ScenarioPtr>& scenarios() const { return scenarios_; }
  const std::vector<std::string>& planners() const { return planners_; }
  long long trials() const { return trials_; }
  /// Const-Speed drives at POMDP-PORCA's mean speed (both in the run, no speed given).
  bool matches_speed() const { return match_speed_; }

  /// Phase 0: every job but matched Const-Speed; phase 1: matched Const-Speed (after phase 0,
  /// whose POMDP-PORCA trials set its speed). In plan order: scenario, planner, trial.
  std::vector<Job> jobs(int phase) const;
  long long total_jobs() const;

  /// Runs one job: the trials.jsonl line (no newline) and the result.
  std::pair<std::string, sim::TrialResult> run_job(const Job& job, const SpeedTable& speeds) const;

  /// Matched speeds from POMDP-PORCA's successful trials; `find` gives a finished trial or null.
  template <class Find>
  SpeedTable matched_speeds(const Find& find) const {
    SpeedTable out;
    if (!match_speed_) return out;
    for (const auto& s : scenarios_) {
      double sum = 0.0;
      long long n = 0;
      for (long long i = 0; i < trials_; ++i) {
        const sim::TrialResult* r = find(s->name, std::string("pomdp-porca"), i);
        if (r && r->reached_goal) {
          sum += r->mean_speed;
          ++n;
        }
      }
      out[s->name] = n > 0 ? std::min(s->vehicle.max_speed, sum / static_cast<double>(n)) : s->vehicle.default_speed;
    }
    return out;
  }

 private:
  nlohmann::json config_;
  std::string hash_;
  std::vector<std::string> files_;
  std::vector<sim::ScenarioPtr> scenarios_;
  std::vector<std::unique_ptr<planners::ScenarioContext>> contexts_;
  std::vector<std::string> planners_;
  planners::PlannerParams params_;
  long long trials_ = 0;
  std::uint64_t seed_ = 1;
  bool match_speed_ = false;
};

/// `--shard K/N`: the jobs whose index in phase 0 is K - 1 modulo N (1 <= K <= N <= 100000).
struct Shard {
  long long k = 1, n = 1;
  bool active() const { return n > 1; }
  bool owns(std::size_t job_index) const { return static_cast<long long>(job_index % static_cast<std::size_t>(n)) == k - 1; }
  std::string text() const { return std::to_string(k) + "/" + std::to_string(n); }
};
/// Parses "K/N"; throws InputError naming `flag`.
Shard parse_shard(const std::string& text, const std::string& flag);

}  // namespace porca::bench
