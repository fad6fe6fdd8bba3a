#include "sim/measures.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace porca::sim {

std::optional<double> ComfortMeasure::rms(double sum_sq, long long n) {
  if (n == 0) return std::nullopt;
  return std::sqrt(sum_sq / static_cast<double>(n));
}

void ComfortMeasure::period(double speed, double period) {
  const double a = (speed - speed_) / period;
  accel_sq_ += a * a;
  accel_max_ = std::max(accel_max_, std::fabs(a));
  ++accels_;
  if (accel_) {
    const double j = (a - *accel_) / period;
    jerk_sq_ += j * j;
    jerk_max_ = std::max(jerk_max_, std::fabs(j));
    ++jerks_;
  }
  accel_ = a;
  const bool moving = speed > kStandingSpeed;
  if (moving_ && !moving) ++stops_;
  moving_ = moving;
  speed_ = speed;
}

void ComfortMeasure::steering(double angle, double dt) {
  if (angle_) {
    const double rate = std::fabs(angle - *angle_) / dt;
    rate_sq_ += rate * rate;
    rate_max_ = std::max(rate_max_, rate);
    ++rates_;
  }
  angle_ = angle;
}

void ComfortMeasure::step(double speed, double dt) {
  if (speed <= kStandingSpeed) standing_s_ += dt;
}

namespace {

/// First t in [0, horizon] with q + u t inside [x0, x1] x [y0, y1] (slabs), or infinity.
double ray_box(const models::Vec2& q, const models::Vec2& u, double x0, double x1, double y0, double y1,
               double horizon) {
  double lo = 0.0, hi = horizon;
  for (int axis = 0; axis < 2; ++axis) {
    const double p = q[axis], d = u[axis], a = axis == 0 ? x0 : y0, b = axis == 0 ? x1 : y1;
    if (d == 0.0) {
      if (p < a || p > b) return std::numeric_limits<double>::infinity();
      continue;
    }
    double t0 = (a - p) / d, t1 = (b - p) / d;
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return std::numeric_limits<double>::infinity();
  }
  return lo;
}

/// First t in [0, horizon] with |q + u t - c| <= r, or infinity.
double ray_circle(const models::Vec2& q, const models::Vec2& u, const models::Vec2& c, double r, double horizon) {
  const models::Vec2 w = q - c;
  const double cc = w.dot(w) - r * r;
  if (cc <= 0.0) return 0.0;
  const double a = u.dot(u), b = w.dot(u);
  if (a == 0.0 || b >= 0.0) return std::numeric_limits<double>::infinity();
  const double disc = b * b - a * cc;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double t = (-b - std::sqrt(disc)) / a;
  return t <= horizon ? t : std::numeric_limits<double>::infinity();
}

}  // namespace

std::optional<double> time_to_contact(double half_length, double half_width, const models::Vec2& q,
                                      const models::Vec2& u, double radius, double horizon) {
  const double hl = half_length, hw = half_width, r = radius;
  double t = std::min(ray_box(q, u, -hl - r, hl + r, -hw, hw, horizon), ray_box(q, u, -hl, hl, -hw - r, hw + r, horizon));
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) t = std::min(t, ray_circle(q, u, models::Vec2(sx * hl, sy * hw), r, horizon));
  }
  if (!std::isfinite(t)) return std::nullopt;
  return t;
}

}  // namespace porca::sim
