#include "planners/pomdp/belief.h"

#include <cmath>

#include "models/preferred_velocity.h"
#include "core/input_error.h"

namespace porca::planners {

IntentionBelief::IntentionBelief(std::vector<sim::Vec2> goals, const BeliefParams& params)
    : goals_(std::move(goals)), params_(params) {
  if (params_.likelihood == Likelihood::kModel) {
    throw InputError("the model likelihood of the intention belief needs a motion model");
  }
}

IntentionBelief::IntentionBelief(const sim::Scenario& scenario, const models::MotionModel& model,
                                 const BeliefParams& params)
    : goals_(scenario.goals), params_(params), scenario_(&scenario), model_(&model) {}

std::vector<double> IntentionBelief::distribution(int id) const {
  const auto it = tracks_.find(id);
  if (it != tracks_.end()) return it->second.p;
  return std::vector<double>(static_cast<std::size_t>(intentions()), 1.0 / intentions());
}

void IntentionBelief::predict_with_model(double dt) {
  const std::size_t n = previous_.pedestrians.size();
  const std::size_t k = static_cast<std::size_t>(intentions());
  model_velocity_.resize(n * k);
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
  for (std::size_t g = 0; g < k; ++g) {
    for (auto& a : agents_) {
      a.pref_velocity = g < goals_.size() ? models::preferred_velocity_toward(
                                                a.position, goals_[g], params_.pref_speed, dt)
                                          : sim::Vec2::Zero();
    }
    if (n > 0) {
      models::CrowdView view{agents_, scenario_->obstacle_set.get(), {&va, 1}};
      model_->compute(view, dt, updates_, workspace_);
    }
    for (std::size_t i = 0; i < n; ++i) model_velocity_[g * n + i] = updates_[i].velocity;
  }
}

void IntentionBelief::multiply(Track& t, const sim::Vec2& v, double dt, int previous_index) {
  const std::size_t k = static_cast<std::size_t>(intentions());
  const std::size_t n = previous_.pedestrians.size();
  double total = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    sim::Vec2 expected = sim::Vec2::Zero();
    if (previous_index >= 0) {
      expected = model_velocity_[i * n + static_cast<std::size_t>(previous_index)];
    } else if (i < goals_.size()) {
      const sim::Vec2 to = goals_[i] - t.position;
      const double d = to.norm();
      // Near its goal an intention predicts slowing down to arrive.
      if (d > 1e-9) expected = std::min(params_.pref_speed, d / dt) * to / d;
    }
    const double like = std::exp(-(v - expected).squaredNorm() / (2.0 * params_.sigma * params_.sigma));
    t.p[i] *= like;
    total += t.p[i];
  }
  for (std::size_t i = 0; i < k; ++i) {
    const double normalised = total > 0 ? t.p[i] / total : 1.0 / static_cast<double>(k);
    t.p[i] = (1.0 - params_.uniform_mix) * normalised + params_.uniform_mix / static_cast<double>(k);
  }
}

void IntentionBelief::update(const sim::Observation& obs) {
  const std::size_t n = static_cast<std::size_t>(intentions());
  const bool with_model = params_.likelihood == Likelihood::kModel;
  const double model_dt = obs.time - previous_.time;
  if (with_model && has_previous_ && model_dt > 1e-9) predict_with_model(model_dt);
  for (const auto& ped : obs.pedestrians) {
    auto it = tracks_.find(ped.id);
    if (it == tracks_.end()) {
      tracks_.emplace(ped.id, Track{ped.position, obs.time, std::vector<double>(n, 1.0 / static_cast<double>(n))});
      continue;
    }
    Track& t = it->second;
    const double dt = obs.time - t.time;
    if (dt <= 1e-9) continue;
    int index = -1;  // the pedestrian's place in the previous observation (model likelihood)
    if (with_model) {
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
  if (with_model) {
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
