#include "models/patience.h"

#include <algorithm>
#include <cmath>

#include "models/linear_program.h"

namespace porca::models {

double patience_objective(const Vec2& v, const Vec2& pref_velocity, double patience) {
  return abs_sq(v - pref_velocity) + std::fabs(abs_sq(v) - abs_sq(pref_velocity)) / patience;
}

namespace {

/// Keeps the best candidate seen, with the keep-right rule on ties.
class Best {
 public:
  Best(const Vec2& pref_velocity, double patience) : pref_(pref_velocity), patience_(patience) {}

  void offer(const Vec2& v) {
    const double f = patience_objective(v, pref_, patience_);
    const double tolerance = 1e-9 * (1.0 + std::fabs(best_f_));
    if (!found_ || f < best_f_ - tolerance ||
        (f <= best_f_ + tolerance && det(pref_, v) < det(pref_, best_))) {
      found_ = true;
      best_f_ = f;
      best_ = v;
    }
  }
  bool found() const { return found_; }
  const Vec2& best() const { return best_; }

 private:
  Vec2 pref_;
  double patience_;
  bool found_ = false;
  double best_f_ = 0.0;
  Vec2 best_ = Vec2::Zero();
};

bool feasible(std::span<const Line> lines, const Vec2& v) {
  for (const Line& l : lines) {
    if (l.violation(v) > 1e-12) return false;
  }
  return true;
}

}  // namespace

bool solve_patience_objective(std::span<const Line> lines, double max_speed,
                              const Vec2& pref_velocity, double patience, Vec2& result) {
  // The closest permitted velocity (ORCA's answer) tells whether the region is empty, and when
  // v_pref itself is permitted it is the minimum (the objective is >= 0 and 0 there).
  Vec2 closest;
  if (solve_lp2(lines, max_speed, pref_velocity, false, closest) < lines.size()) return false;
  const double s = std::sqrt(abs_sq(pref_velocity));
  if (s == 0.0 || abs_sq(closest - pref_velocity) == 0.0) {
    // With v_pref = 0 the objective is (1 + 1/rho)|v|^2: ORCA's closest point again.
    result = closest;
    return true;
  }

  const Vec2 pref_unit = pref_velocity * (1.0 / s);
  const double weight_out = 1.0 + 1.0 / patience;  // |v|^2 coefficient outside |v| = s.
  Best best(pref_velocity, patience);

  if (patience >= 1.0) {
    // Full patience (most agents, most of the time): the inner piece |v| <= s is linear,
    // -2 v.v_pref + const, minimised by the direction LP inside the disc of radius s; the outer
    // piece is 2|v - v_pref/2|^2 + const, minimised by the closest-point LP, and only counts
    // when that point lies outside |v| = s (otherwise the inner piece's circle covers it).
    // Both in expected O(m) instead of the O(m^2) enumeration below.
    Vec2 inner;
    if (solve_lp2(lines, std::min(s, max_speed), pref_unit, true, inner) == lines.size()) {
      best.offer(inner);
    }
    if (s < max_speed) {
      Vec2 outer;
      if (solve_lp2(lines, max_speed, pref_velocity * (1.0 / weight_out), false, outer) ==
              lines.size() &&
          abs_sq(outer) >= sqr(s)) {
        best.offer(outer);
      }
    }
    if (best.found()) {
      result = best.best();
      return true;
    }
  }

  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Line& line = lines[i];
    // Feasible segment [t_left, t_right] of line i: inside the disc and every other half-plane.
    const double dot_product = dot(line.point, line.direction);
    const double discriminant = sqr(dot_product) + sqr(max_speed) - abs_sq(line.point);
    if (discriminant < 0.0) continue;
    const double root = std::sqrt(discriminant);
    double t_left = -dot_product - root;
    double t_right = -dot_product + root;
    bool empty = false;
    for (std::size_t j = 0; j < lines.size() && !empty; ++j) {
      if (j == i) continue;
      const double denominator = det(line.direction, lines[j].direction);
      const double numerator = det(lines[j].direction, line.point - lines[j].point);
      if (std::fabs(denominator) <= kEpsilon) {
        empty = numerator < 0.0;
        continue;
      }
      const double t = numerator / denominator;
      if (denominator >= 0.0) {
        t_right = std::min(t_right, t);
      } else {
        t_left = std::max(t_left, t);
      }
      empty = t_left > t_right;
    }
    if (empty) continue;

    const auto at = [&line](double t) -> Vec2 { return line.point + t * line.direction; };
    best.offer(at(t_left));
    best.offer(at(t_right));
    // Where the line crosses |v| = s the objective changes piece.
    const double d2 = sqr(dot_product) + sqr(s) - abs_sq(line.point);
    if (d2 >= 0.0) {
      const double r2 = std::sqrt(d2);
      for (const double t : {-dot_product - r2, -dot_product + r2}) {
        if (t > t_left && t < t_right) best.offer(at(t));
      }
    }
    // The convex piece's stationary point on this line, when it lies outside |v| = s.
    const double t_star = dot(line.direction, pref_velocity) / weight_out - dot_product;
    if (t_star > t_left && t_star < t_right && abs_sq(at(t_star)) >= sqr(s)) {
      best.offer(at(t_star));
    }
  }
  // On a circle |v| = c the objective only depends on the angle to v_pref: its best point is
  // along v_pref when that is permitted; otherwise an arc end, which a line supplied above.
  const Vec2 inner = std::min(s, max_speed) * pref_unit;
  if (feasible(lines, inner)) best.offer(inner);
  if (s < max_speed) {
    const Vec2 outer = max_speed * pref_unit;
    if (feasible(lines, outer)) best.offer(outer);
  }
  if (!best.found()) {
    // Only rounding can leave no candidate (the region is a sliver): ORCA's point is permitted.
    result = closest;
    return true;
  }
  result = best.best();
  return true;
}

double next_patience(double patience, double new_speed, double pref_speed, double dt,
                     const PatienceParams& params) {
  if (pref_speed <= 0.0) return 1.0;  // A pedestrian who means to stand is never impatient.
  if (new_speed < params.threshold_ratio * pref_speed) {
    return std::max(params.min_patience, patience * std::exp(-dt / params.decay_time));
  }
  return 1.0;
}

}  // namespace porca::models
