// The arithmetic of the comfort, social and safety metrics (trial_meters.cpp), apart from the
// world so that each is tested on hand-made input with a known answer (tests/sim/measures_test.cpp).
// Definitions and sources: docs/METRICS.md.
#pragma once

#include <optional>

#include "models/geometry.h"

namespace porca::sim {

/// Longitudinal comfort of a drive: acceleration and jerk from the speed once per planner period
/// (the vehicle's speed is set once a period), steering rate from the steering angle every
/// physics step, and stops.
class ComfortMeasure {
 public:
  /// m/s: at or below this the vehicle stands (the collision gate's default: control noise aside,
  /// a vehicle this slow is waiting, not driving).
  static constexpr double kStandingSpeed = 0.05;

  explicit ComfortMeasure(double start_speed) : speed_(start_speed), moving_(start_speed > kStandingSpeed) {}
  /// The speed (m/s) set for the period of `period` s that begins now.
  void period(double speed, double period);
  /// The steering angle (rad) of a physics step of `dt` s.
  void steering(double angle, double dt);
  /// A physics step of `dt` s at `speed` m/s (standing time).
  void step(double speed, double dt);

  /// m/s^2, m/s^3, rad/s; nullopt with too few samples (two speeds for an acceleration, three
  /// for a jerk, two steering angles for a rate).
  std::optional<double> accel_rms() const { return rms(accel_sq_, accels_); }
  std::optional<double> accel_max() const { return accels_ ? std::optional<double>(accel_max_) : std::nullopt; }
  std::optional<double> jerk_rms() const { return rms(jerk_sq_, jerks_); }
  std::optional<double> jerk_max() const { return jerks_ ? std::optional<double>(jerk_max_) : std::nullopt; }
  std::optional<double> steering_rate_rms() const { return rms(rate_sq_, rates_); }
  std::optional<double> steering_rate_max() const { return rates_ ? std::optional<double>(rate_max_) : std::nullopt; }
  /// Periods that began standing after the vehicle had moved.
  int stops() const { return stops_; }
  /// s at or below kStandingSpeed, the start included.
  double standing_s() const { return standing_s_; }

 private:
  static std::optional<double> rms(double sum_sq, long long n);
  double speed_;
  bool moving_;
  std::optional<double> accel_;  ///< The last period's acceleration.
  std::optional<double> angle_;  ///< The last step's steering angle.
  double accel_sq_ = 0, jerk_sq_ = 0, rate_sq_ = 0, accel_max_ = 0, jerk_max_ = 0, rate_max_ = 0;
  long long accels_ = 0, jerks_ = 0, rates_ = 0;
  int stops_ = 0;
  double standing_s_ = 0;
};

/// s: when a disc of `radius` at `q` moving at `u` (both in the vehicle's frame: x along its
/// heading, the footprint [-half_length, half_length] x [-half_width, half_width] at rest) first
/// touches the footprint, within `horizon`; 0 when it touches now; nullopt when it does not within
/// the horizon. Exact for straight motion (the disc's centre against the footprint grown by the
/// radius: two slabs and four corner circles).
std::optional<double> time_to_contact(double half_length, double half_width, const models::Vec2& q,
                                      const models::Vec2& u, double radius, double horizon);

/// Personal space after Hall, "The Hidden Dimension" (1966): intimate up to 0.45 m, personal up
/// to 1.2 m, measured from the person's body (disc) to the vehicle's footprint.
inline constexpr double kIntimateDistance = 0.45;
inline constexpr double kPersonalDistance = 1.2;

}  // namespace porca::sim
