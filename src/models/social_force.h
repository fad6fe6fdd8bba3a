// The social force crowd: people as particles accelerated toward their goal and pushed away by
// others, walls and the vehicle ([HM95], with the anisotropic interaction of [M09] and the walls
// of [HFV00]; sources and values in social_force_params.h). No velocity obstacles: this is a crowd
// that no ORCA-based planner was built on, for the robustness benchmark (docs/ROBUSTNESS.md).
//
// One step of dt, per person i with preferred velocity v0 and current velocity v:
//   F   = sum_j f_ij (people) + sum_k f_ik (vehicles) + sum_w f_iw (walls)        [m/s^2]
//   v'  = v0 + tau F + (v - v0 - tau F) exp(-dt / tau)
// the exact solution of dv/dt = (v0 - v) / tau + F with F held over the step (so the relaxation
// has time constant tau at any dt, where explicit Euler would depend on dt), then limited to
// max_speed, then with its component toward any wall, and toward the vehicle's rectangle as it
// stands, limited to what closes the gap in one step. That last rule replaces [HFV00]'s body force
// k (r - d): with k/m = 1500 s^-2 and our 1/9 s step, k dt^2 / m = 18, an explicit step of it would
// throw people back and forth; in the world Box2D resolves the contacts of people with each other
// and the walls. Without it, the soft interaction (2.5 m/s^2 at contact, against 2.4 m/s^2 of drive
// for a person at rest) lets people walk through the vehicle. It does not push anyone out of the
// way of a vehicle that drives into them: that stays a contact, measured as for every crowd.
//
// Person-person [M09]: with e_ij the unit vector from i to j at centre distance d,
//   D = lambda (v_i - v_j) + e_ij,  t = D / |D|,  n = t turned left,  B = gamma |D|,
//   theta = signed angle from t to e_ij,
//   f_ij = -A exp(-d / B) [ exp(-(n' B theta)^2) t + sign(theta) exp(-(n B theta)^2) n ].
// The vehicle is such an other person whose position is the point of its footprint nearest to i
// and whose distance is the gap to the footprint plus i's radius (so touching the rectangle counts
// as touching a person of i's size): people are pushed away from the rectangle, not its centre.
// Walls [HFV00]: f_iw = A_w exp((r_i - d_iw) / B_w) n_iw, n_iw from the wall's nearest point to i.
#pragma once

#include "models/motion_model.h"
#include "models/social_force_params.h"

namespace porca::models {

/// What the social force crowd keeps in a workspace between steps.
struct SocialForceScratch final : ModelScratch {
  AgentKdTree tree;
  std::vector<Vec2> positions;
  ThreadScratch thread;
  std::vector<VehicleShape> vehicle_shapes;  ///< The crowd's vehicles, resolved once per step.
};

class SocialForce final : public MotionModel {
 public:
  explicit SocialForce(const SocialForceParams& params = {}) : params_(params) {}
  std::string_view name() const override { return "social-force"; }
  void compute(const CrowdView& crowd, double dt, std::span<AgentUpdate> out,
               ModelWorkspace& ws) const override;
  const SocialForceParams& params() const { return params_; }

  /// The interaction acceleration (m/s^2) on a person at `position` moving at `velocity` from an
  /// other at `other` moving at `other_velocity`, `distance` apart (m, > 0).
  Vec2 interaction(const Vec2& position, const Vec2& velocity, const Vec2& other,
                   const Vec2& other_velocity, double distance) const;
  /// The acceleration (m/s^2) on agent `a` from the vehicle `shape` moving at `velocity`.
  Vec2 vehicle_force(const Agent& a, const VehicleShape& shape, const Vec2& velocity) const;
  /// The acceleration (m/s^2) on agent `a` from the walls within wall_dist.
  Vec2 wall_force(const Agent& a, const ObstacleSet& obstacles, ThreadScratch& scratch) const;
  /// Limits `velocity`'s component toward each wall within reach to the gap a step of `dt` closes.
  /// Call right after wall_force() for the same agent: it reuses that call's edge list.
  void keep_off_walls(const Agent& a, const ObstacleSet& obstacles, double dt, Vec2& velocity,
                      ThreadScratch& scratch) const;
  /// The same for the vehicle's rectangle as it stands now: a person does not walk into the
  /// vehicle, but one the vehicle drives into is not moved out of its way (that is a contact).
  void keep_off_vehicle(const Agent& a, const VehicleShape& shape, double dt, Vec2& velocity) const;

 private:
  SocialForceParams params_;
};

}  // namespace porca::models
