#include "planners/pomdp/belief.h"

#include <algorithm>
#include <cmath>

#include "models/preferred_velocity.h"
#include "core/input_error.h"

namespace porca::planners {

IntentionBelief::IntentionBelief(std::vector<sim::Vec2> goals, const BeliefParams& params)
    : goals_(std::move(goals)), params_(params), behaviours_{Behaviour{}} {
  if (params_.likelihood == Likelihood::kModel) {
    throw InputError("the model likelihood of the intention belief needs a motion model");
  }
  initial_ = make_initial();
}

IntentionBelief::IntentionBelief(const sim::Scenario& scenario, const models::MotionModel& model,
                                 const BeliefParams& params)
    : goals_(scenario.goals), params_(params),
      behaviours_{Behaviour{params.likelihood == Likelihood::kModel ? &model : nullptr, 1.0}}, scenario_(&scenario) {
  initial_ = make_initial();
}

IntentionBelief::IntentionBelief(const sim::Scenario& scenario, std::vector<Behaviour> behaviours,
                                 const BeliefParams& params)
    : goals_(scenario.goals), params_(params), behaviours_(std::move(behaviours)), scenario_(&scenario) {
  double total = 0.0;
  for (const auto& b : behaviours_) {
    if (!(b.prior > 0.0) || !std::isfinite(b.prior)) throw InputError("a behaviour's prior must be > 0");
    total += b.prior;
  }
  if (behaviours_.empty()) throw InputError("the belief needs at least one behaviour");
  for (auto& b : behaviours_) b.prior /= total;
  initial_ = make_initial();
}

bool IntentionBelief::with_model() const {
  return std::any_of(behaviours_.begin(), behaviours_.end(), [](const Behaviour& b) { return b.model != nullptr; });
}

std::vector<double> IntentionBelief::make_initial() const {
  const std::size_t k = static_cast<std::size_t>(intentions());
  std::vector<double> p(k * behaviours_.size());
  for (std::size_t b = 0; b < behaviours_.size(); ++b) {
    // One behaviour: exactly 1 / k, as before behaviours were tracked.
    const double each = behaviours_.size() == 1 ? 1.0 / static_cast<double>(k) : behaviours_[b].prior / static_cast<double>(k);
    std::fill_n(p.begin() + static_cast<std::ptrdiff_t>(b * k), k, each);
  }
  return p;
}

std::vector<double> IntentionBelief::joint(int id) const {
  const auto it = tracks_.find(id);
  return it != tracks_.end() ? it->second.p : initial_;
}

std::vector<double> IntentionBelief::distribution(int id) const {
  std::vector<double> p = joint(id);
  if (behaviours_.size() == 1) return p;
  const std::size_t k = static_cast<std::size_t>(intentions());
  std::vector<double> marginal(k, 0.0);
  for (std::size_t h = 0; h < p.size(); ++h) marginal[h % k] += p[h];
  return marginal;
}

std::vector<double> IntentionBelief::behaviours(int id) const {
  const std::vector<double> p = joint(id);
  const std::size_t k = static_cast<std::size_t>(intentions());
  std::vector<double> marginal(behaviours_.size(), 0.0);
  for (std::size_t h = 0; h < p.size(); ++h) marginal[h / k] += p[h];
  return marginal;
}

void IntentionBelief::predict_with_model(double dt) {
  const std::size_t n = previous_.pedestrians.size();
  const std::size_t k = static_cast<std::size_t>(intentions());
  model_velocity_.resize(n * k * behaviours_.size());
  agents_.resize(n);
  updates_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& o = previous_.pedestrians[i];
    models::Agent& a = agents_[i];
    a = {};
    a.position = o.position;
    a.velocity = o.velocity;
    a.radius = o.radius;
  }
  const models::VehicleAgent va = sim::vehicle_agent(scenario_->vehicle, previous_.vehicle, previous_.speed);
  for (std::size_t b = 0; b < behaviours_.size(); ++b) {
    const models::MotionModel* model = behaviours_[b].model;
    if (model == nullptr) continue;  // Pref-Vel needs no crowd step
    for (std::size_t g = 0; g < k; ++g) {
      for (auto& a : agents_) {
        a.pref_velocity = g < goals_.size() ? models::preferred_velocity_toward(
                                                  a.position, goals_[g], params_.pref_speed, dt)
                                            : sim::Vec2::Zero();
      }
      if (n > 0) {
        models::CrowdView view{agents_, scenario_->obstacle_set.get(), {&va, 1}};
        model->compute(view, dt, updates_, workspace_);
      }
      for (std::size_t i = 0; i < n; ++i) model_velocity_[(b * k + g) * n + i] = updates_[i].velocity;
    }
  }
}

sim::Vec2 IntentionBelief::expected_velocity(std::size_t b, std::size_t g, int previous_index,
                                             const sim::Vec2& position, double dt) const {
  if (behaviours_[b].model != nullptr) {
    if (previous_index < 0) return sim::Vec2::Zero();
    const std::size_t k = static_cast<std::size_t>(intentions());
    const std::size_t n = previous_.pedestrians.size();
    return model_velocity_[(b * k + g) * n + static_cast<std::size_t>(previous_index)];
  }
  if (g >= goals_.size()) return sim::Vec2::Zero();
  const sim::Vec2 to = goals_[g] - position;
  const double d = to.norm();
  // Near its goal an intention predicts slowing down to arrive.
  return d > 1e-9 ? sim::Vec2(std::min(params_.pref_speed, d / dt) * to / d) : sim::Vec2::Zero();
}

double IntentionBelief::spread(const sim::Vec2& observed) const {
  if (params_.sigma_floor >= 1.0) return params_.sigma;
  // The spread follows the observed speed, the same for every hypothesis: a slow step aside is
  // measured finely against all of them, and no hypothesis gains by predicting slowly.
  return params_.sigma * std::clamp(observed.norm() / params_.pref_speed, params_.sigma_floor, 1.0);
}

double IntentionBelief::likelihood(const sim::Vec2& observed, const sim::Vec2& expected, double sigma) {
  return std::exp(-(observed - expected).squaredNorm() / (2.0 * sigma * sigma));
}

void IntentionBelief::multiply(Track& t, const sim::Vec2& v, double dt, int previous_index) {
  const std::size_t k = static_cast<std::size_t>(intentions());
  const std::size_t m = t.p.size();
  const double sigma = spread(v);
  double total = 0.0;
  for (std::size_t h = 0; h < m; ++h) {
    const sim::Vec2 expected = expected_velocity(h / k, h % k, previous_index, t.position, dt);
    t.p[h] *= likelihood(v, expected, sigma);
    total += t.p[h];
  }
  // The mix keeps every hypothesis alive: toward uniform intentions, and, with several behaviours,
  // toward the behaviours' prior, so that evidence for none (people standing beside a vehicle that
  // stands move the same under every behaviour) leaves the belief where the prior put it.
  if (behaviours_.size() == 1) {
    for (std::size_t h = 0; h < m; ++h) {
      const double normalised = total > 0 ? t.p[h] / total : 1.0 / static_cast<double>(m);
      t.p[h] = (1.0 - params_.uniform_mix) * normalised + params_.uniform_mix / static_cast<double>(m);
    }
    return;
  }
  // Intentions mix within each behaviour (its marginal kept); behaviours mix toward the prior by
  // their own, smaller weight: a goal may change, a way of treating the vehicle does not.
  for (std::size_t h = 0; h < m; ++h) t.p[h] = total > 0 ? t.p[h] / total : initial_[h];
  for (std::size_t b = 0; b < behaviours_.size(); ++b) {
    double marginal = 0.0;
    for (std::size_t g = 0; g < k; ++g) marginal += t.p[b * k + g];
    for (std::size_t g = 0; g < k; ++g) {
      double& p = t.p[b * k + g];
      p = (1.0 - params_.uniform_mix) * p + params_.uniform_mix * marginal / static_cast<double>(k);
      p = (1.0 - params_.behaviour_mix) * p + params_.behaviour_mix * initial_[b * k + g];
    }
  }
}

void IntentionBelief::update(const sim::Observation& obs) {
  const bool model_based = with_model();
  const double model_dt = obs.time - previous_.time;
  if (model_based && has_previous_ && model_dt > 1e-9) predict_with_model(model_dt);
  for (const auto& ped : obs.pedestrians) {
    auto it = tracks_.find(ped.id);
    if (it == tracks_.end()) {
      tracks_.emplace(ped.id, Track{ped.position, obs.time, initial_});
      continue;
    }
    Track& t = it->second;
    const double dt = obs.time - t.time;
    if (dt <= 1e-9) continue;
    int index = -1;  // the pedestrian's place in the previous observation (model likelihood)
    if (model_based) {
      const auto p = previous_index_.find(ped.id);
      // Unseen in the previous observation: no model prediction; wait for the next one.
      if (p == previous_index_.end() || !(model_dt > 1e-9)) {
        t.position = ped.position;
        t.time = obs.time;
        continue;
      }
      index = p->second;
    }
    multiply(t, (ped.position - t.position) / dt, dt, index);
    t.position = ped.position;
    t.time = obs.time;
  }
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (obs.time - it->second.time > params_.forget_after) {
      it = tracks_.erase(it);
    } else {
      ++it;
    }
  }
  if (model_based) {
    previous_.time = obs.time;
    previous_.vehicle = obs.vehicle;
    previous_.speed = obs.speed;
    previous_.pedestrians = obs.pedestrians;
    previous_index_.clear();
    for (std::size_t i = 0; i < obs.pedestrians.size(); ++i) {
      previous_index_[obs.pedestrians[i].id] = static_cast<int>(i);
    }
    has_previous_ = true;
  }
}

}  // namespace porca::planners
