#include "models/motion_model.h"

namespace porca::models {

void step_crowd(const MotionModel& model, std::span<Agent> agents, const ObstacleSet* obstacles,
                std::span<const VehicleAgent> vehicles, double dt, ModelWorkspace& ws) {
  ws.updates.resize(agents.size());
  model.compute(CrowdView{agents, obstacles, vehicles}, dt, ws.updates, ws);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    agents[i].velocity = ws.updates[i].velocity;
    agents[i].patience = ws.updates[i].patience;
    agents[i].position += agents[i].velocity * dt;
  }
}

}  // namespace porca::models
