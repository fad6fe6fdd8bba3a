#include "planners/pomdp/belief.h"

#include <cmath>

namespace porca::planners {

IntentionBelief::IntentionBelief(std::vector<sim::Vec2> goals, const BeliefParams& params)
    : goals_(std::move(goals)), params_(params) {}

std::vector<double> IntentionBelief::distribution(int id) const {
  const auto it = tracks_.find(id);
  if (it != tracks_.end()) return it->second.p;
  return std::vector<double>(static_cast<std::size_t>(intentions()), 1.0 / intentions());
}

void IntentionBelief::update(const sim::Observation& obs) {
  const std::size_t n = static_cast<std::size_t>(intentions());
  for (const auto& ped : obs.pedestrians) {
    auto it = tracks_.find(ped.id);
    if (it == tracks_.end()) {
      tracks_.emplace(ped.id, Track{ped.position, obs.time, std::vector<double>(n, 1.0 / static_cast<double>(n))});
      continue;
    }
    Track& t = it->second;
    const double dt = obs.time - t.time;
    if (dt <= 1e-9) continue;
    const sim::Vec2 v = (ped.position - t.position) / dt;
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      sim::Vec2 expected = sim::Vec2::Zero();
      if (i < goals_.size()) {
        const sim::Vec2 to = goals_[i] - t.position;
        const double d = to.norm();
        // Near its goal an intention predicts slowing down to arrive.
        if (d > 1e-9) expected = std::min(params_.pref_speed, d / dt) * to / d;
      }
      const double like = std::exp(-(v - expected).squaredNorm() / (2.0 * params_.sigma * params_.sigma));
      t.p[i] *= like;
      total += t.p[i];
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double normalised = total > 0 ? t.p[i] / total : 1.0 / static_cast<double>(n);
      t.p[i] = (1.0 - params_.uniform_mix) * normalised + params_.uniform_mix / static_cast<double>(n);
    }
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
}

}  // namespace porca::planners
