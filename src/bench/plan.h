// The benchmark's first stage: a request (BenchConfig) resolved into a plan, the list of jobs
// (scenario, planner, trial index; the seed follows from them), validated before anything runs.
// Every runner (threads, MPI ranks, shards) executes jobs of the same plan through run_job(), so
// a trial's record does not depend on who ran it.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <tuple>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench.h"
#include "planners/planner_params.h"
#include "planners/registry.h"
#include "planners/trial_setup.h"
#include "sim/scenario.h"
#include "sim/trial.h"

namespace porca::bench {

struct Job {
  std::size_t scenario = 0;  ///< Index into the plan's scenarios.
  std::string planner;
  long long trial = 0;
};

/// The matched parameters' values (planner_spec.h, MatchedParameter): planner -> scenario name ->
/// value (the paper's Const-Speed speed, docs/METRICS.md).
using MatchedValues = std::map<std::string, std::map<std::string, double>>;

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
  /// The planners whose matched parameter this run fills (it and its source planner in the
  /// run, the parameter not given), in plan order.
  const std::vector<std::string>& matched_planners() const { return matched_; }
  bool is_matched(const std::string& planner) const;

  /// Phase 0: every job but matched planners'; phase 1: theirs (after phase 0, whose trials of
  /// the source planner set the value). In plan order: scenario, planner, trial.
  std::vector<Job> jobs(int phase) const;
  long long total_jobs() const;

  /// Throws InputError naming `where` unless the trial record `j` belongs to this plan: its
  /// scenario and planner in the run, its trial index in range, its seed the one the plan gives
  /// that trial (a line of another run, say with another --seed, is refused, not kept).
  void check_record(const nlohmann::json& j, const sim::TrialResult& r, const std::string& where) const;

  /// Runs one job: the trials.jsonl line (no newline) and the result. `matched`: the value of
  /// the job's matched parameter, when its planner has one in this run (from matched_values()).
  std::pair<std::string, sim::TrialResult> run_job(const Job& job, std::optional<double> matched = {}) const;

  /// The matched values from the source planners' successful trials (the mean of what the spec
  /// names, clamped into the parameter's range; its default with no success); `find` gives a
  /// finished trial or null.
  using Find = std::function<const sim::TrialResult*(const std::string& scenario, const std::string& planner,
                                                     long long trial)>;
  MatchedValues matched_values(const Find& find) const;
  /// The value for `job` in `values`, if its planner is matched.
  std::optional<double> matched_value(const Job& job, const MatchedValues& values) const;

 private:
  const planners::ConfiguredPlanner& configured(const Job& job, std::optional<double> matched) const;

  nlohmann::json config_;
  std::string hash_;
  std::vector<std::string> files_;
  std::vector<sim::ScenarioPtr> scenarios_;
  std::vector<std::unique_ptr<planners::ScenarioContext>> contexts_;
  std::vector<std::string> planners_;
  /// [scenario][planner index]: each planner's parameters read once for each scenario.
  std::vector<std::vector<planners::ConfiguredPlanner>> configured_;
  std::vector<std::string> matched_;
  planners::PlannerParams params_;
  long long trials_ = 0;
  std::uint64_t seed_ = 1;
  /// A matched planner configured with the value of a phase-1 job, by (scenario, planner, value).
  mutable std::mutex matched_mutex_;
  mutable std::map<std::tuple<std::size_t, std::string, double>, planners::ConfiguredPlanner> matched_configured_;
};

/// The request's flag that a planner's parameter is matched ("const_speed_matched_to_pomdp_porca").
std::string matched_flag_key(const planners::MatchedParameter& m);
/// The manifest's table of matched values ("const_speed_speeds").
std::string matched_values_key(const planners::MatchedParameter& m);
/// `mean` clamped into the parameter's range for `scenario`.
double matched_value_in_range(const std::string& planner, const planners::MatchedParameter& m,
                              const sim::Scenario& scenario, double mean);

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
