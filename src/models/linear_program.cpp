#include "models/linear_program.h"

#include <algorithm>
#include <cmath>

namespace porca::models {

bool solve_lp1(std::span<const Line> lines, std::size_t line_no, double radius, const Vec2& opt,
               bool direction_opt, Vec2& result) {
  const Line& line = lines[line_no];
  const double dot_product = dot(line.point, line.direction);
  const double discriminant = sqr(dot_product) + sqr(radius) - abs_sq(line.point);
  if (discriminant < 0.0) return false;  // The speed disc does not reach this line.

  const double sqrt_discriminant = std::sqrt(discriminant);
  double t_left = -dot_product - sqrt_discriminant;
  double t_right = -dot_product + sqrt_discriminant;

  for (std::size_t i = 0; i < line_no; ++i) {
    const double denominator = det(line.direction, lines[i].direction);
    const double numerator = det(lines[i].direction, line.point - lines[i].point);
    if (std::fabs(denominator) <= kEpsilon) {
      // (Almost) parallel: either line i excludes all of this line, or it cuts nothing.
      if (numerator < 0.0) return false;
      continue;
    }
    const double t = numerator / denominator;
    // A NaN t (from an undefined line) compares false and leaves the bounds alone, as in the
    // reference library; we never build such lines, so this is only a second line of defence.
    if (denominator >= 0.0) {
      t_right = std::min(t_right, t);
    } else {
      t_left = std::max(t_left, t);
    }
    if (t_left > t_right) return false;
  }

  if (direction_opt) {
    result = dot(opt, line.direction) > 0.0 ? Vec2(line.point + t_right * line.direction)
                                            : Vec2(line.point + t_left * line.direction);
  } else {
    const double t = dot(line.direction, opt - line.point);
    if (t < t_left) {
      result = line.point + t_left * line.direction;
    } else if (t > t_right) {
      result = line.point + t_right * line.direction;
    } else {
      result = line.point + t * line.direction;
    }
  }
  return true;
}

std::size_t solve_lp2(std::span<const Line> lines, double radius, const Vec2& opt,
                      bool direction_opt, Vec2& result) {
  if (direction_opt) {
    result = opt * radius;  // opt is a unit vector: the farthest point of the disc along it.
  } else if (abs_sq(opt) > sqr(radius)) {
    result = normalized(opt) * radius;
  } else {
    result = opt;
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (det(lines[i].direction, lines[i].point - result) > 0.0) {
      const Vec2 previous = result;
      if (!solve_lp1(lines, i, radius, opt, direction_opt, result)) {
        result = previous;
        return i;
      }
    }
  }
  return lines.size();
}

void solve_lp3(std::span<const Line> lines, std::size_t num_hard, std::size_t begin_line,
               double radius, Vec2& result, LpScratch& scratch) {
  double distance = 0.0;  // The largest violation so far.
  for (std::size_t i = begin_line; i < lines.size(); ++i) {
    if (det(lines[i].direction, lines[i].point - result) <= distance) continue;

    // Line i is violated more than the current optimum allows: re-optimise on the set of
    // velocities where line i and every earlier soft line are violated equally (their
    // bisectors), keeping the hard lines as they are.
    std::vector<Line>& projected = scratch.projected;
    projected.assign(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(num_hard));
    for (std::size_t j = num_hard; j < i; ++j) {
      Line bisector;
      const double determinant = det(lines[i].direction, lines[j].direction);
      if (std::fabs(determinant) <= kEpsilon) {
        if (dot(lines[i].direction, lines[j].direction) > 0.0) continue;  // Same direction.
        bisector.point = 0.5 * (lines[i].point + lines[j].point);       // Opposite.
      } else {
        bisector.point = lines[i].point +
                         (det(lines[j].direction, lines[i].point - lines[j].point) / determinant) *
                             lines[i].direction;
      }
      bisector.direction = normalized(lines[j].direction - lines[i].direction);
      projected.push_back(bisector);
    }

    const Vec2 previous = result;
    if (solve_lp2(projected, radius, perp(lines[i].direction), true, result) <
        projected.size()) {
      // In exact arithmetic this cannot fail (the current result is feasible); when rounding
      // makes it fail, keep the current result, as the reference library does.
      result = previous;
    }
    distance = det(lines[i].direction, lines[i].point - result);
  }
}

bool solve_orca_velocity(std::span<const Line> lines, std::size_t num_hard, double max_speed,
                         const Vec2& pref_velocity, Vec2& result, LpScratch& scratch) {
  const std::size_t line_fail = solve_lp2(lines, max_speed, pref_velocity, false, result);
  if (line_fail < lines.size()) {
    solve_lp3(lines, num_hard, line_fail, max_speed, result, scratch);
    return false;
  }
  return true;
}

}  // namespace porca::models
