#include "planners/pomdp/pomdp_planner.h"

#include <algorithm>

namespace porca::planners {

PomdpPlanner::PomdpPlanner(std::string name, sim::ScenarioPtr scenario,
                           std::unique_ptr<models::MotionModel> model, const DespotParams& despot,
                           const DrivingPomdpParams& pomdp, const BeliefParams& belief)
    : name_(std::move(name)), scenario_(scenario), model_(std::move(model)),
      despot_params_(despot), pomdp_params_(pomdp), belief_(*scenario, *model_, belief) {}

sim::Command PomdpPlanner::decide(const sim::Observation& obs, Rng& rng) {
  belief_.update(obs);
  // The n nearest pedestrians within range (ties by id, so the choice is deterministic).
  std::vector<std::pair<double, std::size_t>> near;
  for (std::size_t i = 0; i < obs.pedestrians.size(); ++i) {
    const double d = (obs.pedestrians[i].position - obs.vehicle.position).norm();
    if (d <= pomdp_params_.range) near.emplace_back(d, i);
  }
  std::sort(near.begin(), near.end());
  if (near.size() > static_cast<std::size_t>(pomdp_params_.max_pedestrians)) {
    near.resize(static_cast<std::size_t>(pomdp_params_.max_pedestrians));
  }
  std::vector<std::vector<double>> dist;
  nearest_ids_.clear();
  for (const auto& [d, i] : near) {
    dist.push_back(belief_.distribution(obs.pedestrians[i].id));
    nearest_ids_.push_back(obs.pedestrians[i].id);
  }

  // K scenarios from the factored belief.
  particles_.resize(static_cast<std::size_t>(despot_params_.scenarios));
  for (auto& s : particles_) {
    s.arc = obs.path_arc;
    s.speed = obs.speed;
    s.step = 0;
    s.pedestrians.resize(near.size());
    for (std::size_t j = 0; j < near.size(); ++j) {
      const auto& o = obs.pedestrians[near[j].second];
      auto& p = s.pedestrians[j];
      p.position = o.position;
      p.velocity = o.velocity;
      p.radius = o.radius;
      p.patience = 1.0;
      double u = rng.uniform();
      int k = 0;
      const auto& pr = dist[j];
      while (k + 1 < static_cast<int>(pr.size()) && u >= pr[static_cast<std::size_t>(k)]) {
        u -= pr[static_cast<std::size_t>(k)];
        ++k;
      }
      p.intention = k;
    }
  }
  const DrivingPomdp pomdp(*scenario_, *model_, *obs.path, pomdp_params_, obs.vehicles);
  if (despot_) {
    despot_->set_model(pomdp);
  } else {
    despot_.emplace(pomdp, despot_params_);
  }
  DespotStats ds;
  const int a = despot_->search(particles_, rng.next(), &ds);
  root_actions_ = despot_->root_actions();
  stats_ = {};
  stats_.trials = ds.trials;
  stats_.nodes = ds.nodes;
  stats_.expansion_steps = ds.particle_steps;
  stats_.rollout_steps = ds.rollout_steps;
  stats_.depth = ds.max_depth;
  stats_.lower = ds.lower;
  stats_.upper = ds.upper;
  sim::Command c;
  c.action = speed_action(a);
  return c;
}

nlohmann::json PomdpPlanner::decision_info() const {
  nlohmann::json info;
  info["bounds"] = nlohmann::json::array();
  for (const auto& b : root_actions_) info["bounds"].push_back({b.action, b.lower, b.upper});
  info["beliefs"] = nlohmann::json::array();
  for (std::size_t k = 0; k < nearest_ids_.size() && k < kTracedBeliefs; ++k) {
    info["beliefs"].push_back({nearest_ids_[k], belief_.distribution(nearest_ids_[k])});
  }
  return info;
}

}  // namespace porca::planners
