#include "bench/plan.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "planners/planner_fields.h"
#include "planners/registry.h"
#include "sim/input_error.h"
#include "sim/rng.h"
#include "sim/scenario_settings.h"
#include "sim/text_format.h"

namespace porca::bench {

namespace {

std::string hex(std::uint64_t x) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(x));
  return buf;
}

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return hex(hash_name(s.str()));
}

std::vector<std::string> resolve_planners(const std::vector<std::string>& requested) {
  std::vector<std::string> out;
  const auto known = planners::planner_names();
  for (const auto& p : requested) {
    if (p == "all") {
      for (const auto& k : known) {
        if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
      }
      continue;
    }
    if (std::find(known.begin(), known.end(), p) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("--planners: unknown planner '" + p + "' (planners: " + list + ")");
    }
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  if (out.empty()) throw InputError("--planners: no planner given");
  return out;
}

}  // namespace

BenchPlan::BenchPlan(const BenchConfig& c) : trials_(c.trials), seed_(c.seed) {
  if (c.trials < 1 || c.trials > kMaxTrials) {
    throw InputError("--trials " + std::to_string(c.trials) + ": expected an integer in [1, " +
                     std::to_string(kMaxTrials) + "]");
  }
  if (c.threads < 0 || c.threads > kMaxThreads) {
    throw InputError("--threads " + std::to_string(c.threads) + ": expected an integer in [0, " +
                     std::to_string(kMaxThreads) + "] (0: every core)");
  }
  for (const auto& s : c.scenarios) {
    if (s == "all") {
      for (const auto& f : sim::shipped_scenarios()) files_.push_back(f);
    } else {
      files_.push_back(sim::resolve_scenario_path(s));
    }
  }
  if (files_.empty()) throw InputError("--scenarios: no scenario given");
  std::vector<sim::ScenarioSetting> settings;
  for (const auto& item : c.set) settings.push_back(sim::parse_setting(item, "--set"));
  std::set<std::string> names;
  for (const auto& f : files_) {
    scenarios_.push_back(sim::load_scenario(f, settings));
    if (!names.insert(scenarios_.back()->name).second) {
      throw InputError("--scenarios: scenario '" + scenarios_.back()->name + "' given twice");
    }
  }
  planners_ = resolve_planners(c.planners);
  for (const auto& item : c.params) params_.add(item);
  planners::validate_params(params_);
  for (const auto& [key, value] : params_.values()) {
    const std::string planner = key.substr(0, key.find('.'));
    if (std::find(planners_.begin(), planners_.end(), planner) == planners_.end()) {
      throw InputError("--param " + key + "=" + value + ": planner '" + planner + "' is not in this run (--planners)");
    }
  }
  const bool has_porca = std::find(planners_.begin(), planners_.end(), "pomdp-porca") != planners_.end();
  match_speed_ = has_porca && !params_.has("const-speed.speed");

  config_["scenarios"] = nlohmann::json::array();
  for (std::size_t i = 0; i < scenarios_.size(); ++i) {
    config_["scenarios"].push_back({{"name", scenarios_[i]->name}, {"file", files_[i]}, {"sha", file_hash(files_[i])}});
  }
  config_["planners"] = planners_;
  config_["trials"] = c.trials;
  config_["seed"] = c.seed;
  config_["params"] = params_.values();
  config_["const_speed_matched_to_pomdp_porca"] = match_speed_;
  if (!settings.empty()) {
    config_["set"] = nlohmann::json::array();
    for (const auto& st : settings) config_["set"].push_back(st.text());
  }
  if (!c.extra.empty()) config_["extra"] = c.extra;
  hash_ = hex(hash_name(config_.dump()));

  // The path planner and initial paths, once per scenario (may throw: no path).
  for (const auto& s : scenarios_) contexts_.push_back(std::make_unique<planners::ScenarioContext>(s));
  // Every planner must be constructible with these parameters (ranges), before any trial.
  for (std::size_t s = 0; s < scenarios_.size(); ++s) {
    for (const auto& p : planners_) (void)planners::make_planner(p, *contexts_[s], params_);
  }
}

std::vector<Job> BenchPlan::jobs(int phase) const {
  std::vector<Job> out;
  for (std::size_t s = 0; s < scenarios_.size(); ++s) {
    for (const auto& p : planners_) {
      const bool matched = p == "const-speed" && match_speed_;
      if ((phase == 1) != matched) continue;
      for (long long i = 0; i < trials_; ++i) out.push_back({s, p, i});
    }
  }
  return out;
}

long long BenchPlan::total_jobs() const {
  return static_cast<long long>(scenarios_.size() * planners_.size()) * trials_;
}

std::pair<std::string, sim::TrialResult> BenchPlan::run_job(const Job& job, const SpeedTable& speeds) const {
  const sim::Scenario& sc = *scenarios_[job.scenario];
  planners::PlannerParams p = params_;
  if (job.planner == "const-speed" && speeds.count(sc.name)) {
    p.set("const-speed.speed", format_double(speeds.at(sc.name)));
  }
  const std::uint64_t seed = trial_seed(seed_, sc.name, static_cast<std::uint64_t>(job.trial));
  const sim::TrialResult r = planners::run_named_trial(*contexts_[job.scenario], job.planner, p, seed);
  nlohmann::json j = r.to_json();
  j["trial"] = job.trial;
  if (job.planner == "const-speed") {
    j["const_speed"] =
        planners::read_params(planners::const_speed_fields(), job.planner, p, planners::resolver(sc)).speed;
  }
  return {j.dump(), r};
}

Shard parse_shard(const std::string& text, const std::string& flag) {
  const auto slash = text.find('/');
  const auto bad = [&] {
    return InputError(flag + " " + text + ": expected K/N with 1 <= K <= N <= 100000 (e.g. 2/4)");
  };
  if (slash == std::string::npos) throw bad();
  const auto k = parse_integer(text.substr(0, slash)), n = parse_integer(text.substr(slash + 1));
  if (!k || !n || *n < 1 || *n > 100000 || *k < 1 || *k > *n) throw bad();
  return {*k, *n};
}

}  // namespace porca::bench
