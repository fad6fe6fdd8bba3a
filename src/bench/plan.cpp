#include "bench/plan.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "planners/registry.h"
#include "core/input_error.h"
#include "core/rng.h"
#include "sim/scenario_settings.h"
#include "core/text_format.h"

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
    if (p == "all" || p == "paper") {
      for (const auto& k : p == "all" ? known : planners::paper_planner_names()) {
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

std::string matched_flag_key(const planners::MatchedParameter& m) {
  std::string to = m.to;
  std::replace(to.begin(), to.end(), '-', '_');
  return m.key + "_matched_to_" + to;
}

std::string matched_values_key(const planners::MatchedParameter& m) { return m.key + "_" + m.param + "s"; }

double matched_value_in_range(const std::string& planner, const planners::MatchedParameter& m,
                              const sim::Scenario& scenario, double mean) {
  for (const auto& f : planners::planner_spec(planner).params) {
    if (f.name != m.param) continue;
    const core::Resolve resolve = planners::resolver(scenario);
    const auto value = [&](const core::Bound& b) { return b.field.empty() ? b.value : resolve(b.field); };
    return std::clamp(mean, value(f.range.lo), value(f.range.hi));
  }
  throw std::logic_error("matched parameter '" + m.param + "' is not a parameter of " + planner);
}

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
  const std::vector<sim::ScenarioSetting> settings = sim::parse_settings(c.set, "--set");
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
  for (const auto& p : planners_) {
    const auto& m = planners::planner_spec(p).matched;
    if (m && std::find(planners_.begin(), planners_.end(), m->to) != planners_.end() && !params_.has(p + "." + m->param)) {
      matched_.push_back(p);
    }
  }

  config_["scenarios"] = nlohmann::json::array();
  for (std::size_t i = 0; i < scenarios_.size(); ++i) {
    config_["scenarios"].push_back({{"name", scenarios_[i]->name}, {"file", files_[i]}, {"sha", file_hash(files_[i])}});
  }
  config_["planners"] = planners_;
  config_["trials"] = c.trials;
  config_["seed"] = c.seed;
  config_["params"] = params_.values();
  for (const planners::PlannerSpec* p : planners::planner_specs()) {
    // Recorded for every planner with a matched parameter, in this run or not (the request's hash).
    if (p->matched) config_[matched_flag_key(*p->matched)] = is_matched(p->name);
  }
  if (!settings.empty()) {
    config_["set"] = nlohmann::json::array();
    for (const auto& st : settings) config_["set"].push_back(st.text());
  }
  if (!c.extra.empty()) config_["extra"] = c.extra;
  hash_ = hex(hash_name(config_.dump()));

  // The path planner and initial paths, once per scenario (may throw: no path).
  for (const auto& s : scenarios_) contexts_.push_back(std::make_unique<planners::ScenarioContext>(s));
  // Every planner's parameters read (and checked) once per scenario, and one instance built,
  // before any trial: what a planner refuses (a world too large for its grid) fails here.
  for (std::size_t s = 0; s < scenarios_.size(); ++s) {
    configured_.emplace_back();
    for (const auto& p : planners_) {
      configured_.back().push_back(planners::configure_planner(p, *contexts_[s], params_));
      (void)configured_.back().back().make();
    }
  }
}

void BenchPlan::check_record(const nlohmann::json& j, const sim::TrialResult& r, const std::string& where) const {
  const auto scenario = std::find_if(scenarios_.begin(), scenarios_.end(),
                                     [&](const sim::ScenarioPtr& s) { return s->name == r.scenario; });
  if (scenario == scenarios_.end()) throw InputError(where + ": scenario '" + r.scenario + "' is not in this run");
  if (std::find(planners_.begin(), planners_.end(), r.planner) == planners_.end()) {
    throw InputError(where + ": planner '" + r.planner + "' is not in this run");
  }
  if (!j.contains("trial") || !j["trial"].is_number_integer()) throw InputError(where + ": no trial index");
  const long long trial = j["trial"].get<long long>();
  if (trial < 0 || trial >= trials_) {
    throw InputError(where + ": trial " + std::to_string(trial) + " is not in this run (trials 0-" +
                     std::to_string(trials_ - 1) + ")");
  }
  const std::uint64_t seed = trial_seed(seed_, r.scenario, static_cast<std::uint64_t>(trial));
  if (r.seed != seed) {
    throw InputError(where + ": seed " + std::to_string(r.seed) + " is not trial " + std::to_string(trial) +
                     "'s in this run (" + std::to_string(seed) + "): a record of another run");
  }
}

bool BenchPlan::is_matched(const std::string& planner) const {
  return std::find(matched_.begin(), matched_.end(), planner) != matched_.end();
}

MatchedValues BenchPlan::matched_values(const Find& find) const {
  MatchedValues out;
  for (const auto& p : matched_) {
    const planners::MatchedParameter& m = *planners::planner_spec(p).matched;
    for (std::size_t s = 0; s < scenarios_.size(); ++s) {
      double sum = 0.0;
      long long n = 0;
      for (long long i = 0; i < trials_; ++i) {
        const sim::TrialResult* r = find(scenarios_[s]->name, m.to, i);
        if (r && r->reached_goal) {
          sum += m.of(*r);
          ++n;
        }
      }
      // With no success to take the mean of: the value the planner is configured with (its default).
      const std::size_t index = static_cast<std::size_t>(std::find(planners_.begin(), planners_.end(), p) - planners_.begin());
      out[p][scenarios_[s]->name] = n > 0 ? matched_value_in_range(p, m, *scenarios_[s], sum / static_cast<double>(n))
                                          : configured_[s][index].number(m.param);
    }
  }
  return out;
}

std::optional<double> BenchPlan::matched_value(const Job& job, const MatchedValues& values) const {
  const auto p = values.find(job.planner);
  if (p == values.end()) return std::nullopt;
  const auto v = p->second.find(scenarios_[job.scenario]->name);
  if (v == p->second.end()) return std::nullopt;
  return v->second;
}

std::vector<Job> BenchPlan::jobs(int phase) const {
  std::vector<Job> out;
  for (std::size_t s = 0; s < scenarios_.size(); ++s) {
    for (const auto& p : planners_) {
      const bool matched = is_matched(p);
      if ((phase == 1) != matched) continue;
      for (long long i = 0; i < trials_; ++i) out.push_back({s, p, i});
    }
  }
  return out;
}

long long BenchPlan::total_jobs() const {
  return static_cast<long long>(scenarios_.size() * planners_.size()) * trials_;
}

const planners::ConfiguredPlanner& BenchPlan::configured(const Job& job, std::optional<double> matched) const {
  const std::size_t index = static_cast<std::size_t>(
      std::find(planners_.begin(), planners_.end(), job.planner) - planners_.begin());
  if (!matched) return configured_[job.scenario][index];
  // Configured once per (scenario, value), through the parameter's text as a user would give it.
  const std::lock_guard<std::mutex> lock(matched_mutex_);
  const auto key = std::make_tuple(job.scenario, job.planner, *matched);
  auto it = matched_configured_.find(key);
  if (it == matched_configured_.end()) {
    planners::PlannerParams p = params_;
    p.set(job.planner + "." + planners::planner_spec(job.planner).matched->param, format_double(*matched));
    it = matched_configured_.emplace(key, planners::configure_planner(job.planner, *contexts_[job.scenario], p)).first;
  }
  return it->second;
}

std::pair<std::string, sim::TrialResult> BenchPlan::run_job(const Job& job, std::optional<double> matched) const {
  const sim::Scenario& sc = *scenarios_[job.scenario];
  const planners::ConfiguredPlanner& planner = configured(job, matched);
  const std::uint64_t seed = trial_seed(seed_, sc.name, static_cast<std::uint64_t>(job.trial));
  const auto instance = planner.make();
  const sim::TrialResult r = planners::run_trial_with(*contexts_[job.scenario], *instance, seed);
  nlohmann::json j = r.to_json();
  j["trial"] = job.trial;
  if (const auto& m = planners::planner_spec(job.planner).matched) j[m->key] = planner.number(m->param);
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
