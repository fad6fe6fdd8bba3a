#include "sim/model_spec.h"
#include "bench/belief_eval.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "core/stats.h"
#include "planners/const_speed.h"
#include "planners/registry.h"
#include "planners/pomdp/behaviours.h"
#include "planners/pomdp/belief.h"
#include "planners/pomdp/pomdp_planner.h"
#include "planners/trial_setup.h"
#include "core/input_error.h"
#include "core/rng.h"
#include "sim/scenario_settings.h"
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
  long long walking = 0;           ///< Counted people moving faster than kWalking,
  long long walking_stopping = 0;  ///< and of those, the ones the belief gives P(stop) > 0.5.
};

/// m/s: a person observed faster than this is walking, whatever their intention: a belief that
/// they mean to stop mistakes them (the adaptive belief did, docs/PLANNERS.md).
constexpr double kWalking = 0.5;

/// m: a person who came this close to the vehicle's centre has met it.
constexpr double kMetVehicle = 3.0;

/// The world's crowd model as one of the behaviours `names` (the adaptive planner's, in its
/// order, planners/pomdp/behaviours.h), or -1 when it is none of them: Pref-Vel and Const-Vel
/// people are oblivious.
int behaviour_of(const std::string& model, const std::vector<std::string>& names) {
  const std::string as = model == "pref-vel" || model == "const-vel" ? "oblivious" : model;
  const auto it = std::find(names.begin(), names.end(), as);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

/// Per horizon: the probability of each person's true behaviour, and how many were classified
/// as each behaviour.
struct BehaviourSamples {
  std::vector<double> p_true;
  std::vector<long long> classified;  ///< Per behaviour.
  long long people = 0;
};

double adaptive_sigma_floor(const BeliefEvalConfig& c) {
  return c.sigma_floor.value_or(planners::pomdp_fields("pomdp-adaptive").defaults().belief.sigma_floor);
}

/// A person's record over a trial: when first seen, when (if ever) the belief first gave their
/// true behaviour P > 0.9, and whether they met the vehicle.
struct PersonRecord {
  double seen = 0.0;
  double reached = -1.0;
  bool met = false;
  bool has_truth = false;
};

struct TrialSamples {
  std::vector<Samples> intentions;            ///< [likelihood][horizon].
  std::vector<Samples> adaptive_intentions;   ///< [horizon]: the adaptive belief's intention marginal.
  std::vector<BehaviourSamples> behaviours;   ///< [horizon].
  std::map<int, PersonRecord> people;
};

/// Const-Speed with the belief trackers riding along, scored against the ground truth that the
/// trial's on_step hook hands it (planners never see it).
class Observer final : public sim::Planner {
 public:
  Observer(const sim::Scenario& s, const models::MotionModel& model,
           const planners::BehaviourSet& behaviour_set, const BeliefEvalConfig& c)
      : drive_(s.vehicle.default_speed), horizons_(c.horizons), stop_(static_cast<int>(s.goals.size())),
        world_behaviour_(behaviour_of(s.crowd.model, behaviour_set.names)) {
    for (const auto l : kLikelihoods) {
      planners::BeliefParams p;
      p.sigma = c.sigma;
      p.likelihood = l;
      beliefs_.emplace_back(s, model, p);
    }
    planners::BeliefParams p;
    p.sigma = c.sigma;
    p.sigma_floor = adaptive_sigma_floor(c);
    behaviour_belief_.emplace(s, planners::belief_behaviours(behaviour_set.models, behaviour_set.priors), p);
    out_.intentions.resize(beliefs_.size() * horizons_.size());
    out_.behaviours.resize(horizons_.size());
    out_.adaptive_intentions.resize(horizons_.size());
    for (auto& h : out_.behaviours) h.classified.assign(behaviour_set.names.size(), 0);
  }
  std::string_view name() const override { return "belief-observer"; }

  void see_truth(const sim::World& w) {
    truth_.clear();
    replayed_.clear();
    for (const auto& p : w.pedestrians()) {
      truth_[p.id] = p.intention == sim::kStopIntention ? stop_ : p.intention;
      if (p.track != nullptr) replayed_.insert(p.id);
    }
    if (initial_.empty()) initial_ = truth_;
  }

  sim::Command decide(const sim::Observation& obs, Rng& rng) override {
    for (auto& b : beliefs_) b.update(obs);
    behaviour_belief_->update(obs);
    follow_people(obs);
    for (std::size_t h = 0; h < horizons_.size(); ++h) {
      if (std::fabs(obs.time - horizons_[h]) > 1e-6) continue;
      for (std::size_t b = 0; b < beliefs_.size(); ++b) score(beliefs_[b], obs, out_.intentions[b * horizons_.size() + h]);
      score_behaviours(obs, out_.behaviours[h]);
      score(*behaviour_belief_, obs, out_.adaptive_intentions[h]);
    }
    return drive_.decide(obs, rng);
  }

  const TrialSamples& samples() const { return out_; }

 private:
  /// The true behaviour of pedestrian `id`, or -1 (replayed, or a model that is none of them).
  int true_behaviour(int id) const { return replayed_.count(id) ? -1 : world_behaviour_; }

  void follow_people(const sim::Observation& obs) {
    for (const auto& ped : obs.pedestrians) {
      auto [it, fresh] = out_.people.try_emplace(ped.id);
      PersonRecord& r = it->second;
      if (fresh) r.seen = obs.time;
      r.met = r.met || (ped.position - obs.vehicle.position).norm() <= kMetVehicle;
      const int truth = true_behaviour(ped.id);
      r.has_truth = truth >= 0;
      if (truth >= 0 && r.reached < 0 && behaviour_belief_->behaviours(ped.id)[static_cast<std::size_t>(truth)] > 0.9) {
        r.reached = obs.time;
      }
    }
  }

  void score_behaviours(const sim::Observation& obs, BehaviourSamples& out) const {
    for (const auto& ped : obs.pedestrians) {
      const auto b = behaviour_belief_->behaviours(ped.id);
      ++out.classified[static_cast<std::size_t>(std::max_element(b.begin(), b.end()) - b.begin())];
      ++out.people;
      const int truth = true_behaviour(ped.id);
      if (truth >= 0) out.p_true.push_back(b[static_cast<std::size_t>(truth)]);
    }
  }

  void score(const planners::IntentionBelief& belief, const sim::Observation& obs, Samples& out) const {
    for (std::size_t i = 0; i < obs.pedestrians.size(); ++i) {
      const int id = obs.pedestrians[i].id;
      const auto now = truth_.find(id), first = initial_.find(id);
      if (now == truth_.end() || first == initial_.end() || now->second != first->second) continue;  // changed goal
      const auto p = belief.distribution(id);
      const auto truth = static_cast<std::size_t>(now->second);
      out.p_true.push_back(p[truth]);
      if (std::max_element(p.begin(), p.end()) - p.begin() == static_cast<long>(truth)) ++out.top1;
      if (obs.pedestrians[i].velocity.norm() > kWalking) {
        ++out.walking;
        out.walking_stopping += p[static_cast<std::size_t>(stop_)] > 0.5;
      }
    }
  }

  planners::ConstSpeed drive_;
  std::vector<double> horizons_;
  int stop_;
  int world_behaviour_;
  std::vector<planners::IntentionBelief> beliefs_;
  std::optional<planners::IntentionBelief> behaviour_belief_;
  std::map<int, int> truth_, initial_;  ///< Pedestrian id -> intention (stop = goals.size()).
  std::set<int> replayed_;
  TrialSamples out_;
};

nlohmann::json rate_json(long long k, long long n) {
  return {{"value", n ? nlohmann::json(static_cast<double>(k) / static_cast<double>(n)) : nlohmann::json(nullptr)},
          {"ci95", core::wilson_interval(k, n)}, {"count", k}, {"of", n}};
}

nlohmann::json mean_json(const std::vector<double>& xs) {
  const core::MeanInterval m = core::mean_interval(xs);
  return {{"value", m.n ? nlohmann::json(m.mean) : nlohmann::json(nullptr)}, {"ci95", m.ci95}, {"n", m.n}};
}

/// One horizon's intention scores, pooled over trials in trial order (the same at any thread count).
nlohmann::json intention_json(double t, const std::vector<TrialSamples>& trials,
                              const std::function<const Samples&(const TrialSamples&)>& pick) {
  Samples all;
  for (const auto& trial : trials) {
    const Samples& s = pick(trial);
    all.p_true.insert(all.p_true.end(), s.p_true.begin(), s.p_true.end());
    all.top1 += s.top1;
    all.walking += s.walking;
    all.walking_stopping += s.walking_stopping;
  }
  const auto n = static_cast<long long>(all.p_true.size());
  return {{"t", t}, {"p_true", mean_json(all.p_true)}, {"top1", rate_json(all.top1, n)},
          {"walking_believed_stopping", rate_json(all.walking_stopping, all.walking)}};
}

/// How many of the people with a known behaviour (those meeting `filter`) reached P > 0.9 on it,
/// and after how many seconds of being seen.
nlohmann::json reach_json(const std::vector<TrialSamples>& trials, bool met_only) {
  long long people = 0, reached = 0;
  std::vector<double> seconds;
  for (const auto& t : trials) {
    for (const auto& [id, r] : t.people) {
      if (!r.has_truth || (met_only && !r.met)) continue;
      ++people;
      if (r.reached >= 0) {
        ++reached;
        seconds.push_back(r.reached - r.seen);
      }
    }
  }
  std::vector<double> sorted = seconds;
  std::sort(sorted.begin(), sorted.end());
  const nlohmann::json median = sorted.empty() ? nlohmann::json(nullptr) : nlohmann::json(sorted[sorted.size() / 2]);
  return {{"reached", rate_json(reached, people)}, {"seconds", mean_json(seconds)}, {"seconds_median", median}};
}

nlohmann::json behaviours_json(const sim::Scenario& scenario, const planners::BehaviourSet& set,
                               const std::vector<TrialSamples>& trials, const std::vector<double>& horizons) {
  const auto& names = set.names;
  const int truth = behaviour_of(scenario.crowd.model, names);
  nlohmann::json prior_json;
  for (std::size_t b = 0; b < names.size(); ++b) prior_json[names[b]] = set.priors[b];
  nlohmann::json out = {{"truth", truth >= 0 ? nlohmann::json(names[static_cast<std::size_t>(truth)]) : nlohmann::json(nullptr)},
                        {"world_model", scenario.crowd.model},
                        {"prior", prior_json},
                        {"horizons", nlohmann::json::array()}};
  for (std::size_t h = 0; h < horizons.size(); ++h) {
    BehaviourSamples all;
    all.classified.assign(names.size(), 0);
    for (const auto& t : trials) {  // trial order: the same at any thread count
      const auto& s = t.behaviours[h];
      all.p_true.insert(all.p_true.end(), s.p_true.begin(), s.p_true.end());
      for (std::size_t b = 0; b < names.size(); ++b) all.classified[b] += s.classified[b];
      all.people += s.people;
    }
    nlohmann::json classified;
    for (std::size_t b = 0; b < names.size(); ++b) classified[names[b]] = rate_json(all.classified[b], all.people);
    out["horizons"].push_back({{"t", horizons[h]}, {"p_true", mean_json(all.p_true)}, {"classified", classified}});
  }
  out["intentions"] = nlohmann::json::array();
  for (std::size_t h = 0; h < horizons.size(); ++h) {
    out["intentions"].push_back(intention_json(horizons[h], trials, [h](const TrialSamples& t) -> const Samples& {
      return t.adaptive_intentions[h];
    }));
  }
  out["reach_p90"] = {{"everyone", reach_json(trials, false)}, {"met_vehicle", reach_json(trials, true)},
                      {"met_within_m", kMetVehicle}};
  return out;
}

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
  if (c.sigma_floor && !(*c.sigma_floor > 0 && *c.sigma_floor <= 1)) {
    throw InputError("--sigma-floor: value " + std::to_string(*c.sigma_floor) + " is not allowed; expected (0, 1]");
  }
  if (c.threads < 0 || c.threads > 1024) {
    throw InputError("--threads " + std::to_string(c.threads) + ": expected an integer in [0, 1024]");
  }
  const sim::ScenarioPtr compiled =
      sim::load_scenario(sim::resolve_scenario_path(c.scenario), sim::parse_settings(c.set, "--set"));
  const sim::Scenario& scenario = *compiled;
  const auto model = sim::make_model(c.model, scenario.crowd.params, "--model");
  // The adaptive planner's behaviours at its default priors (those with a prior of 0 left out).
  const planners::BehaviourSet behaviour_set =
      planners::make_behaviours(planners::pomdp_fields("pomdp-adaptive").defaults().behaviours, scenario);
  const planners::ScenarioContext context(compiled);

  std::vector<TrialSamples> per_trial(static_cast<std::size_t>(c.trials));
  const int threads = c.threads > 0 ? c.threads : omp_get_max_threads();
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (long long t = 0; t < c.trials; ++t) {
    Observer observer(scenario, *model, behaviour_set, c);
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
  out["sigma_floor"] = adaptive_sigma_floor(c);
  out["vehicle"] = std::string(planners::kRecordingPlanner) + " at vehicle.default_speed";
  out["likelihoods"] = nlohmann::json::array();
  const std::size_t nh = c.horizons.size();
  for (std::size_t b = 0; b < std::size(kLikelihoods); ++b) {
    nlohmann::json row = {{"likelihood", likelihood_name(kLikelihoods[b])}, {"horizons", nlohmann::json::array()}};
    for (std::size_t h = 0; h < nh; ++h) {
      row["horizons"].push_back(intention_json(c.horizons[h], per_trial, [b, h, nh](const TrialSamples& t) -> const Samples& {
        return t.intentions[b * nh + h];
      }));
    }
    out["likelihoods"].push_back(row);
  }
  out["behaviours"] = behaviours_json(scenario, behaviour_set, per_trial, c.horizons);
  return out;
}

}  // namespace porca::bench
