// The behaviours pomdp-adaptive tells apart (docs/PLANNERS.md): how a person may move, each a
// motion model (null: oblivious) with its prior, in one fixed order that the planner, its belief
// and `porca belief-eval` share.
//  - porca: yields to the vehicle and to others (the paper's model).
//  - social-force: pushed by the vehicle and by the others (docs/MODELS.md).
//  - oblivious: Pref-Vel toward its intention, blind to the vehicle and to everyone.
//  - vehicle-blind: PORCA among people, the vehicle unseen: a person who avoids the crowd but
//    not the car. Recorded people replayed into our world are this (they avoid each other and
//    never see our vehicle), and the belief took them for PORCA before it had this hypothesis
//    (results/recorded_behaviours.json): it then expected them to give way.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "models/motion_model.h"
#include "planners/pomdp/belief.h"
#include "sim/scenario.h"

namespace porca::planners {

/// A prior of 0 leaves the behaviour out. Vehicle-blind is out by default: on the development
/// runs (docs/PROTOCOL_ADAPTIVE.md) it changed no outcome but cost a model pass per step.
struct BehaviourPriors {
  double porca = 0.5;          ///< Yields to the vehicle and to others.
  double social_force = 0.25;  ///< Pushed by forces from the vehicle and others.
  double oblivious = 0.25;     ///< Ignores the vehicle and the others.
  double vehicle_blind = 0.0;  ///< Avoids the others, ignores the vehicle.
};

/// A motion model with our vehicle taken out of its view: `inner` sees every agent, obstacle and
/// other vehicle, not the first vehicle of CrowdView::vehicles, which is ours wherever the POMDP
/// and its belief build a view (DrivingPomdp puts ours first; the belief shows ours alone).
class VehicleBlind final : public models::MotionModel {
 public:
  explicit VehicleBlind(std::unique_ptr<models::MotionModel> inner);
  std::string_view name() const override { return "vehicle-blind"; }
  void compute(const models::CrowdView& crowd, double dt, std::span<models::AgentUpdate> out,
               models::ModelWorkspace& ws) const override;

 private:
  std::unique_ptr<models::MotionModel> inner_;
};

/// The behaviours with a prior above 0, in the fixed order, their models built with the
/// scenario's crowd parameters.
struct BehaviourSet {
  std::vector<std::unique_ptr<models::MotionModel>> models;  ///< Null: oblivious.
  std::vector<double> priors;
  std::vector<std::string> names;  ///< "porca", "social-force", "oblivious", "vehicle-blind".
};
BehaviourSet make_behaviours(const BehaviourPriors& priors, const sim::Scenario& scenario);

/// Every behaviour's name, in the fixed order.
const std::vector<std::string>& behaviour_names();

/// The belief's view of behaviours (models[i] with priors[i]; the models must outlive it).
std::vector<Behaviour> belief_behaviours(const std::vector<std::unique_ptr<models::MotionModel>>& models,
                                         const std::vector<double>& priors);

}  // namespace porca::planners
