#include "models/porca.h"

namespace porca::models {

AgentUpdate Porca::choose_velocity(const Agent& agent, std::span<const Line> lines,
                                   std::size_t num_hard, double dt,
                                   ThreadScratch& scratch) const {
  AgentUpdate u;
  u.feasible = solve_patience_objective(lines, agent.max_speed, agent.pref_velocity,
                                        agent.patience, u.velocity);
  if (!u.feasible) {
    solve_orca_velocity(lines, num_hard, agent.max_speed, agent.pref_velocity, u.velocity,
                        scratch.lp);
  }
  const double pref_speed = std::sqrt(abs_sq(agent.pref_velocity));
  u.patience = next_patience(agent.patience, std::sqrt(abs_sq(u.velocity)), pref_speed, dt,
                             params_.patience);
  return u;
}

}  // namespace porca::models
