// The vehicle's own kinematics: a kinematic bicycle whose speed changes only by the planner's
// actions (paper §V-B2) and whose steering comes from a pure-pursuit path follower, or from a
// planner that steers (Dynamic-Hybrid-A*).
#pragma once

#include "models/swept_contact.h"
#include "sim/path.h"
#include "sim/planner_interface.h"
#include "core/rng.h"
#include "sim/scenario.h"

namespace porca::sim {

struct VehicleState {
  Pose pose;
  double speed = 0.0;     ///< m/s, in [0, max_speed].
  double steering = 0.0;  ///< rad: the last steering angle applied.
  double path_arc = 0.0;  ///< m: arc length of the pose's projection on the path.
};

/// The speed a command asks for over the next planner period: the current speed changed by
/// +-acceleration x period (paper §V-B2: ACCELERATE, MAINTAIN, DECELERATE), or Const-Speed's
/// target; not yet clamped.
inline double commanded_speed(const VehicleSpec& spec, double period, double speed,
                              SpeedAction action) {
  return speed + static_cast<int>(action) * spec.acceleration * period;
}

/// Imperfect speed control (paper §V-B4, "a small Gaussian noise to the transition"): whatever
/// the action, MAINTAIN included, the speed reached is the commanded one plus N(0, control_noise),
/// clamped to [0, max_speed]; with control_noise_model kWhenMoving, a command to stand (a commanded
/// speed at or below zero) is kept exactly. The world and the POMDP both call this, with their own
/// streams. `unit_normal`: the stream's rng.normal(), drawn by the caller whatever the command
/// (unused without control noise), so that the POMDP can draw a step's normals once for all the
/// states that share its stream, and the stream does not depend on the noise model.
inline double noisy_speed(const VehicleSpec& spec, double commanded, double unit_normal) {
  const bool holds = spec.control_noise_model == VehicleSpec::ControlNoise::kWhenMoving && commanded <= 0.0;
  const double noise = spec.control_noise > 0 && !holds ? 0.0 + spec.control_noise * unit_normal : 0.0;
  return std::clamp(commanded + noise, 0.0, spec.max_speed);
}
/// The same, drawing the normal from `rng` (only when there is control noise).
inline double noisy_speed(const VehicleSpec& spec, double commanded, Rng& rng) {
  return noisy_speed(spec, commanded, spec.control_noise > 0 ? rng.normal() : 0.0);
}

/// The speed over the next planner period after `command`.
inline double next_speed(const VehicleSpec& spec, double period, double speed,
                         const Command& command, Rng& rng) {
  const double commanded = command.target_speed
                               ? *command.target_speed
                               : commanded_speed(spec, period, speed, command.action);
  return noisy_speed(spec, commanded, rng);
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

/// Heading change (rad) of the kinematic bicycle over `dt` at `speed` with `steering` held.
inline double turn_over(const VehicleSpec& spec, double speed, double steering, double dt) {
  return speed * std::tan(steering) / spec.wheelbase * dt;
}

/// One step of the kinematic bicycle (reference point: the footprint's centre; the heading rate
/// is v tan(steer) / wheelbase), integrated along the exact arc.
inline Pose step_pose(const VehicleSpec& spec, const Pose& pose, double speed, double steering,
                      double dt) {
  const double turn = turn_over(spec, speed, steering, dt);
  Pose next = pose;
  next.position += models::arc_displacement(pose.heading, speed * dt, turn);
  next.heading = std::remainder(pose.heading + turn, 2.0 * M_PI);
  return next;
}

/// The footprint's motion over the same step, for the continuous collision test: its end pose is
/// step_pose()'s, computed by the same expression.
inline models::VehicleSweep vehicle_sweep(const VehicleSpec& spec, const Pose& pose, double speed,
                                          double steering, double dt) {
  models::VehicleSweep s;
  s.position = pose.position;
  s.heading = pose.heading;
  s.distance = speed * dt;
  s.turn = turn_over(spec, speed, steering, dt);
  s.duration = dt;
  s.half_length = 0.5 * spec.length;
  s.half_width = 0.5 * spec.width;
  return s;
}

}  // namespace porca::sim
