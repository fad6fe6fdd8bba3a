#include "models/simple_models.h"

namespace porca::models {

void ConstVel::compute(const CrowdView& crowd, double /*dt*/, std::span<AgentUpdate> out,
                       ModelWorkspace& /*ws*/) const {
  for (std::size_t i = 0; i < crowd.agents.size(); ++i) {
    out[i] = {crowd.agents[i].velocity, crowd.agents[i].patience, true};
  }
}

void PrefVel::compute(const CrowdView& crowd, double /*dt*/, std::span<AgentUpdate> out,
                      ModelWorkspace& /*ws*/) const {
  for (std::size_t i = 0; i < crowd.agents.size(); ++i) {
    const Agent& a = crowd.agents[i];
    out[i] = {preferred_velocity_within_max(a), a.patience, true};
  }
}

}  // namespace porca::models
