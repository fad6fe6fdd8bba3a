#include "planners/pomdp/behaviours.h"

#include "sim/model_spec.h"

namespace porca::planners {

VehicleBlind::VehicleBlind(std::unique_ptr<models::MotionModel> inner) : inner_(std::move(inner)) {}

void VehicleBlind::compute(const models::CrowdView& crowd, double dt, std::span<models::AgentUpdate> out,
                           models::ModelWorkspace& ws) const {
  models::CrowdView blind = crowd;
  if (!blind.vehicles.empty()) blind.vehicles = blind.vehicles.subspan(1);
  inner_->compute(blind, dt, out, ws);
}

const std::vector<std::string>& behaviour_names() {
  static const std::vector<std::string> names = {"porca", "social-force", "oblivious", "vehicle-blind"};
  return names;
}

BehaviourSet make_behaviours(const BehaviourPriors& p, const sim::Scenario& sc) {
  const auto model = [&sc](const char* name) {
    return sim::make_model(name, sc.crowd.params, sc.file, "/crowd/params");
  };
  BehaviourSet set;
  const auto add = [&set](double prior, const std::string& name, std::unique_ptr<models::MotionModel> m) {
    if (!(prior > 0.0)) return;
    set.models.push_back(std::move(m));
    set.priors.push_back(prior);
    set.names.push_back(name);
  };
  const auto& names = behaviour_names();
  add(p.porca, names[0], model("porca"));
  add(p.social_force, names[1], model("social-force"));
  add(p.oblivious, names[2], nullptr);
  add(p.vehicle_blind, names[3], std::make_unique<VehicleBlind>(model("porca")));
  return set;
}

}  // namespace porca::planners
