// POMDP-PORCA and POMDP-Pref-Vel (the paper's §V): the speed planner that keeps an intention
// belief and solves the driving POMDP online with DESPOT every planner period, along the path
// (steering by the path follower). The two differ only in the motion model inside the POMDP.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "models/motion_model.h"
#include "planners/pomdp/behaviours.h"
#include "planners/pomdp/belief.h"
#include "planners/pomdp/despot.h"
#include "planners/pomdp/driving_pomdp.h"
#include "planners/pomdp/keep_clear.h"
#include "planners/planner_spec.h"
#include "sim/planner_interface.h"

namespace porca::planners {

/// The adaptive POMDP's prior over how a person it has not yet seen interact moves
/// (docs/PLANNERS.md). Each in [0, 1], normalised; at least one > 0; a 0 leaves that behaviour
/// out of the belief and the search (a 1 for porca alone is POMDP-PORCA with the model
/// likelihood). Trade-off: weight on the non-yielding behaviours makes the planner wait for
/// people who would have given way (slower in a PORCA crowd); too little leaves it believing
/// that a walker who does not yield will, until the walker has shown it.
/// Everything the POMDP planners read: the search, the model, the belief.
struct PomdpConfig {
  DespotParams despot;
  DrivingPomdpParams pomdp;
  BeliefParams belief;
  std::string motion_model;  ///< The model inside the POMDP (sim/model_spec.h).
  BehaviourPriors behaviours;  ///< pomdp-adaptive only.
  /// pomdp-adaptive only: after the search, an action under which some particle (some sampled
  /// behaviour) collides within the next period is replaced by DECELERATE when that collides in
  /// fewer particles. Counted (`safety_overrides`) and traced (`safety_override`).
  bool safety_brake = true;
  /// pomdp-adaptive only: do not enter a narrow passage that is not clear (keep_clear.h);
  /// counted (`keep_clear_holds`) and traced (`keep_clear_hold`).
  KeepClearParams keep_clear;
};

/// `planner`: "pomdp-porca", "pomdp-pref-vel" (they differ in the default motion model) or
/// "pomdp-adaptive" (no motion_model or belief_likelihood: behaviour priors instead).
const core::FieldTable<PomdpConfig>& pomdp_fields(const std::string& planner);
const PlannerSpec& pomdp_porca_spec();
const PlannerSpec& pomdp_pref_vel_spec();
/// The POMDP whose belief tracks each person's behaviour as well as intention (docs/PLANNERS.md).
const PlannerSpec& pomdp_adaptive_spec();

class PomdpPlanner final : public sim::Planner {
 public:
  /// `name`: "pomdp-porca" or "pomdp-pref-vel"; `model`: the motion model inside the POMDP.
  PomdpPlanner(std::string name, sim::ScenarioPtr scenario,
               std::unique_ptr<models::MotionModel> model, const DespotParams& despot,
               const DrivingPomdpParams& pomdp, const BeliefParams& belief);
  /// A belief over behaviours too: `models[b]` moves the people of behaviour b (null:
  /// oblivious), `priors[b]` is its prior; particles carry sampled behaviours.
  PomdpPlanner(std::string name, sim::ScenarioPtr scenario,
               std::vector<std::unique_ptr<models::MotionModel>> models, const std::vector<double>& priors,
               const DespotParams& despot, const DrivingPomdpParams& pomdp, const BeliefParams& belief,
               bool safety_brake = false, const KeepClearParams& keep_clear = {});
  std::string_view name() const override { return name_; }
  sim::Command decide(const sim::Observation& obs, Rng& rng) override;
  const sim::DecisionStats& last_stats() const override { return stats_; }
  /// The root's action bounds and the belief of the (at most kTracedBeliefs) nearest pedestrians.
  nlohmann::json decision_info() const override;
  static constexpr std::size_t kTracedBeliefs = 5;

  const IntentionBelief& belief() const { return belief_; }
  /// The root's actions of the last decision with their bounds (0 ACCELERATE, 1 MAINTAIN, 2 DECELERATE).
  const std::vector<Despot<DrivingPomdp>::ActionBounds>& root_actions() const { return root_actions_; }

 private:
  std::string name_;
  sim::ScenarioPtr scenario_;
  std::vector<std::unique_ptr<models::MotionModel>> models_;  ///< By behaviour (null: oblivious).
  std::vector<const models::MotionModel*> behaviours_;  ///< Empty: one behaviour, models_[0].
  DespotParams despot_params_;
  DrivingPomdpParams pomdp_params_;
  IntentionBelief belief_;
  sim::DecisionStats stats_;
  std::vector<DrivingPomdp::State> particles_;
  std::vector<Despot<DrivingPomdp>::ActionBounds> root_actions_;
  std::vector<int> nearest_ids_;  ///< The last decision's pedestrians, nearest first.
  bool safety_brake_ = false;
  bool safety_override_ = false;  ///< The last decision's action was the safety brake's.
  KeepClear keep_clear_;
  bool keep_clear_hold_ = false;  ///< The last decision's action was the keep-clear rule's.
  /// How many particles collide within one period under `action` (each particle's own stream
  /// derive_seed(stream, k), the same for every action).
  int collisions_within_a_period(const DrivingPomdp& pomdp, int action, std::uint64_t stream) const;
  /// Does the belief take pedestrian `id` for PORCA with more than keep_clear_trust?
  bool trusted_to_make_way(int id) const;
  /// One search object for all decisions, so that its memory outlives each (it is pointed at
  /// each decision's DrivingPomdp; a search depends on nothing of the one before).
  std::optional<Despot<DrivingPomdp>> despot_;
};

}  // namespace porca::planners
