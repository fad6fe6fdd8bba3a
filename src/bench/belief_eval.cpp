#include "sim/model_spec.h"
#include "bench/belief_eval.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "core/stats.h"
#include "planners/const_speed.h"
#include "planners/registry.h"
#include "planners/pomdp/belief.h"
#include "planners/trial_setup.h"
#include "core/input_error.h"
#include "core/rng.h"
#include "sim/trial.h"
#include "sim/world.h"

namespace porca::bench {

namespace {

constexpr planners::Likelihood kLikelihoods[] = {planners::Likelihood::kPrefVel,
                                                 planners::Likelihood::kModel};
const char* likelihood_name(planners::Likelihood l) {
  return l == planners::Likelihood::kModel ? "model" : "pref-vel";
}

/// Per likelihood and horizon: the probability given to each counted pedestrian's true
/// intention, and whether it was the most probable one.
struct Samples {
  std::vector<double> p_true;
  long long top1 = 0;
};

/// Const-Speed with the belief trackers riding along, scored against the ground truth that the
/// trial's on_step hook hands it (planners never see it).
class Observer final : public sim::Planner {
 public:
  Observer(const sim::Scenario& s, const models::MotionModel& model, const BeliefEvalConfig& c)
      : drive_(s.vehicle.default_speed), horizons_(c.horizons), stop_(static_cast<int>(s.goals.size())) {
    for (const auto l : kLikelihoods) {
      planners::BeliefParams p;
      p.sigma = c.sigma;
      p.likelihood = l;
      beliefs_.emplace_back(s, model, p);
    }
    samples_.resize(beliefs_.size() * horizons_.size());
  }
  std::string_view name() const override { return "belief-observer"; }

  void see_truth(const sim::World& w) {
    truth_.clear();
    for (const auto& p : w.pedestrians()) truth_[p.id] = p.intention == sim::kStopIntention ? stop_ : p.intention;
    if (initial_.empty()) initial_ = truth_;
  }

  sim::Command decide(const sim::Observation& obs, Rng& rng) override {
    for (auto& b : beliefs_) b.update(obs);
    for (std::size_t h = 0; h < horizons_.size(); ++h) {
      if (std::fabs(obs.time - horizons_[h]) > 1e-6) continue;
      for (std::size_t b = 0; b < beliefs_.size(); ++b) score(beliefs_[b], obs, samples_[b * horizons_.size() + h]);
    }
    return drive_.decide(obs, rng);
  }

  const std::vector<Samples>& samples() const { return samples_; }

 private:
  void score(const planners::IntentionBelief& belief, const sim::Observation& obs, Samples& out) const {
    for (std::size_t i = 0; i < obs.pedestrians.size(); ++i) {
      const int id = obs.pedestrians[i].id;
      const auto now = truth_.find(id), first = initial_.find(id);
      if (now == truth_.end() || first == initial_.end() || now->second != first->second) continue;  // changed goal
      const auto p = belief.distribution(id);
      const auto truth = static_cast<std::size_t>(now->second);
      out.p_true.push_back(p[truth]);
      if (std::max_element(p.begin(), p.end()) - p.begin() == static_cast<long>(truth)) ++out.top1;
    }
  }

  planners::ConstSpeed drive_;
  std::vector<double> horizons_;
  int stop_;
  std::vector<planners::IntentionBelief> beliefs_;
  std::map<int, int> truth_, initial_;  ///< Pedestrian id -> intention (stop = goals.size()).
  std::vector<Samples> samples_;      ///< [likelihood][horizon].
};

}  // namespace

nlohmann::json evaluate_belief(const BeliefEvalConfig& c) {
  if (c.trials < 1 || c.trials > 1000000) {
    throw InputError("--trials " + std::to_string(c.trials) + ": expected an integer in [1, 1000000]");
  }
  if (c.horizons.empty()) throw InputError("--horizons: give at least one time");
  for (const double h : c.horizons) {
    if (!(h > 0 && h <= 3600)) {
      throw InputError("--horizons: value " + std::to_string(h) + " is not allowed; expected seconds in (0, 3600]");
    }
  }
  if (!(c.sigma > 0 && c.sigma <= 10)) {
    throw InputError("--sigma: value " + std::to_string(c.sigma) + " is not allowed; expected m/s in (0, 10]");
  }
  if (c.threads < 0 || c.threads > 1024) {
    throw InputError("--threads " + std::to_string(c.threads) + ": expected an integer in [0, 1024]");
  }
  const sim::ScenarioPtr compiled = sim::load_scenario(sim::resolve_scenario_path(c.scenario));
  const sim::Scenario& scenario = *compiled;
  const auto model = sim::make_model(c.model, scenario.crowd.params, "--model");
  const planners::ScenarioContext context(compiled);

  std::vector<std::vector<Samples>> per_trial(static_cast<std::size_t>(c.trials));
  const int threads = c.threads > 0 ? c.threads : omp_get_max_threads();
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (long long t = 0; t < c.trials; ++t) {
    Observer observer(scenario, *model, c);
    sim::TrialOptions options;
    options.on_step = [&observer](const sim::World& w) { observer.see_truth(w); };
    const std::uint64_t seed = trial_seed(c.seed, scenario.name, static_cast<std::uint64_t>(t));
    sim::run_trial(compiled, observer, context.initial_path(), seed, options);
    per_trial[static_cast<std::size_t>(t)] = observer.samples();
  }

  nlohmann::json out;
  out["scenario"] = scenario.name;
  out["trials"] = c.trials;
  out["seed"] = c.seed;
  out["model"] = c.model;
  out["sigma"] = c.sigma;
  out["vehicle"] = std::string(planners::kRecordingPlanner) + " at vehicle.default_speed";
  out["likelihoods"] = nlohmann::json::array();
  const std::size_t nh = c.horizons.size();
  for (std::size_t b = 0; b < std::size(kLikelihoods); ++b) {
    nlohmann::json row = {{"likelihood", likelihood_name(kLikelihoods[b])}, {"horizons", nlohmann::json::array()}};
    for (std::size_t h = 0; h < nh; ++h) {
      Samples all;
      for (const auto& trial : per_trial) {  // trial order: the same at any thread count
        const Samples& s = trial[b * nh + h];
        all.p_true.insert(all.p_true.end(), s.p_true.begin(), s.p_true.end());
        all.top1 += s.top1;
      }
      const core::MeanInterval m = core::mean_interval(all.p_true);
      const auto n = static_cast<long long>(all.p_true.size());
      const auto w = core::wilson_interval(all.top1, n);
      row["horizons"].push_back(
          {{"t", c.horizons[h]},
           {"p_true", {{"value", n ? nlohmann::json(m.mean) : nlohmann::json(nullptr)}, {"ci95", m.ci95}, {"n", n}}},
           {"top1", {{"value", n ? nlohmann::json(static_cast<double>(all.top1) / static_cast<double>(n)) : nlohmann::json(nullptr)},
                     {"ci95", w}, {"count", all.top1}, {"of", n}}}});
    }
    out["likelihoods"].push_back(row);
  }
  return out;
}

}  // namespace porca::bench
