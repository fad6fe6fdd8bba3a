// The vehicle's own kinematics: a kinematic bicycle whose speed changes only by the planner's
// actions (paper §V-B2) and whose steering comes from a pure-pursuit path follower, or from a
// planner that steers (Dynamic-Hybrid-A*).
#pragma once

#include "sim/path.h"
#include "sim/planner_interface.h"
#include "sim/rng.h"
#include "sim/scenario.h"

namespace porca::sim {

struct VehicleState {
  Pose pose;
  double speed = 0.0;     ///< m/s, in [0, max_speed].
  double steering = 0.0;  ///< rad: the last steering angle applied.
  double path_arc = 0.0;  ///< m: arc length of the pose's projection on the path.
};

/// Applies one speed action for one planner period: the speed changes by +-acceleration*period
/// plus Gaussian control noise (only when it changes), clamped to [0, max_speed]. A target speed
/// (const-speed) replaces the action.
inline double next_speed(const VehicleSpec& spec, double period, double speed,
                         const Command& command, Rng& rng) {
  if (command.target_speed) return std::clamp(*command.target_speed, 0.0, spec.max_speed);
  if (command.action == SpeedAction::kMaintain) return speed;
  const double dv = static_cast<int>(command.action) * spec.acceleration * period;
  const double noise = spec.control_noise > 0 ? rng.normal(0.0, spec.control_noise) : 0.0;
  return std::clamp(speed + dv + noise, 0.0, spec.max_speed);
}

/// Pure pursuit (Coulter 1992) toward the point one look-ahead distance further along the path.
inline double pure_pursuit_steering(const VehicleSpec& spec, const VehicleState& v,
                                    const Path& path) {
  if (path.empty()) return 0.0;
  const double lookahead = spec.lookahead + spec.lookahead_gain * v.speed;
  const Vec2 target = path.point_at(v.path_arc + lookahead);
  const Vec2 to = target - v.pose.position;
  const double dist = to.norm();
  if (dist < 1e-6) return 0.0;
  const double alpha = std::atan2(to.y(), to.x()) - v.pose.heading;
  const double steer = std::atan2(2.0 * spec.wheelbase * std::sin(alpha), dist);
  return std::clamp(steer, -spec.max_steer, spec.max_steer);
}

/// One step of the kinematic bicycle (reference point: the footprint's centre; the heading rate
/// is v tan(steer) / wheelbase), integrated along the exact arc.
inline Pose step_pose(const VehicleSpec& spec, const Pose& pose, double speed, double steering,
                      double dt) {
  const double omega = speed * std::tan(steering) / spec.wheelbase;
  Pose next = pose;
  const double dh = omega * dt;
  if (std::fabs(dh) < 1e-9) {
    next.position += speed * dt * Vec2(std::cos(pose.heading), std::sin(pose.heading));
  } else {
    const double r = speed / omega;
    next.position += r * Vec2(std::sin(pose.heading + dh) - std::sin(pose.heading),
                              std::cos(pose.heading) - std::cos(pose.heading + dh));
  }
  next.heading = std::remainder(pose.heading + dh, 2.0 * M_PI);
  return next;
}

}  // namespace porca::sim
