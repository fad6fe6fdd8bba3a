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

std::vector<Behaviour> belief_behaviours(const std::vector<std::unique_ptr<models::MotionModel>>& models,
                                         const std::vector<double>& priors) {
  std::vector<Behaviour> b;
  for (std::size_t i = 0; i < models.size(); ++i) b.push_back({models[i].get(), priors.at(i)});
  return b;
}

BehaviourSet make_behaviours(const BehaviourPriors& p, const sim::Scenario& sc) {
  const auto model = [&sc](const char* name) {
    return sim::make_model(name, sc.crowd.params, sc.file, "/crowd/params");
  };
  BehaviourSet set;
  const auto& names = behaviour_names();
  const double priors[] = {p.porca, p.social_force, p.oblivious, p.vehicle_blind};
  for (std::size_t b = 0; b < names.size(); ++b) {
    if (!(priors[b] > 0.0)) continue;  // left out
    set.models.push_back(b == 0   ? model("porca")
                         : b == 1 ? model("social-force")
                         : b == 2 ? nullptr  // oblivious
                                  : std::make_unique<VehicleBlind>(model("porca")));
    set.priors.push_back(priors[b]);
    set.names.push_back(names[b]);
  }
  return set;
}

}  // namespace porca::planners
