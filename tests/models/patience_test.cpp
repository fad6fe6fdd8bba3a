#include "models/patience.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "models/linear_program.h"

namespace porca::models {
namespace {

bool permitted(const std::vector<Line>& lines, double max_speed, const Vec2& v, double tol) {
  if (v.norm() > max_speed + tol) return false;
  for (const Line& l : lines) {
    if (l.violation(v) > tol) return false;
  }
  return true;
}

// Brute force over a fine grid of permitted velocities: the exact solver's value can never be
// above the best grid value, and its answer must be permitted.
TEST(PatienceObjective, ExactAgainstBruteForceGrid) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr int kCases = 3000;
  constexpr int kGrid = 161;
  int feasible_cases = 0;
  for (int c = 0; c < kCases; ++c) {
    const double max_speed = 0.5 + 1.5 * unit(rng);
    const double pref_speed = 2.5 * unit(rng);
    const double pref_angle = 2.0 * M_PI * unit(rng);
    const Vec2 pref = pref_speed * Vec2(std::cos(pref_angle), std::sin(pref_angle));
    const double patience = c % 4 == 0 ? 1.0 : 0.1 + 0.9 * unit(rng);
    std::vector<Line> lines(static_cast<std::size_t>(c % 7));
    for (Line& l : lines) {
      const double a = 2.0 * M_PI * unit(rng);
      const double b = 2.0 * M_PI * unit(rng);
      l.point = max_speed * 0.9 * unit(rng) * Vec2(std::cos(a), std::sin(a));
      l.direction = Vec2(std::cos(b), std::sin(b));
    }
    Vec2 v;
    const bool ok = solve_patience_objective(lines, max_speed, pref, patience, v);
    Vec2 lp;
    const bool lp_ok = solve_lp2(lines, max_speed, pref, false, lp) == lines.size();
    ASSERT_EQ(ok, lp_ok) << "case " << c;
    if (!ok) continue;
    ++feasible_cases;
    ASSERT_TRUE(permitted(lines, max_speed, v, 1e-9)) << "case " << c;
    const double f = patience_objective(v, pref, patience);
    double grid_best = INFINITY;
    for (int i = 0; i < kGrid; ++i) {
      for (int j = 0; j < kGrid; ++j) {
        const Vec2 g(max_speed * (2.0 * i / (kGrid - 1) - 1.0),
                     max_speed * (2.0 * j / (kGrid - 1) - 1.0));
        if (permitted(lines, max_speed, g, 0.0)) {
          grid_best = std::min(grid_best, patience_objective(g, pref, patience));
        }
      }
    }
    EXPECT_LE(f, grid_best + 1e-9) << "case " << c << ": solver " << f << " grid " << grid_best;
  }
  EXPECT_GT(feasible_cases, kCases / 2);
}

TEST(PatienceObjective, PermittedPreferredVelocityIsTheAnswer) {
  Vec2 v;
  ASSERT_TRUE(solve_patience_objective({}, 1.5, Vec2(1.2, 0.0), 0.3, v));
  EXPECT_EQ(v, Vec2(1.2, 0.0));
}

TEST(PatienceObjective, BlockedAheadDetoursAtSpeedInsteadOfSlowing) {
  // Only v.x <= 0.3 is permitted. ORCA slows to (0.3, 0); PORCA keeps its speed and turns.
  const std::vector<Line> lines = {Line{Vec2(0.3, 0.0), Vec2(0.0, 1.0)}};
  Vec2 orca;
  LpScratch s;
  solve_orca_velocity(lines, 0, 1.2, Vec2(1.2, 0.0), orca, s);
  EXPECT_NEAR(orca.x(), 0.3, 1e-12);
  EXPECT_NEAR(orca.y(), 0.0, 1e-12);
  Vec2 v;
  ASSERT_TRUE(solve_patience_objective(lines, 1.2, Vec2(1.2, 0.0), 1.0, v));
  EXPECT_NEAR(v.norm(), 1.2, 1e-9);
  EXPECT_NEAR(v.x(), 0.3, 1e-9);
  EXPECT_LT(v.y(), 0.0);  // Ties keep right.
}

TEST(PatienceObjective, StopIntentionIsOrcasClosestPoint) {
  const std::vector<Line> lines = {Line{Vec2(-0.4, 0.0), Vec2(0.0, 1.0)}};
  Vec2 v;
  ASSERT_TRUE(solve_patience_objective(lines, 1.5, Vec2::Zero(), 1.0, v));
  EXPECT_NEAR(v.x(), -0.4, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
}

TEST(PatienceObjective, EmptyRegionReportsInfeasible) {
  const std::vector<Line> lines = {Line{Vec2(-0.5, 0.0), Vec2(0.0, 1.0)},
                                   Line{Vec2(0.5, 0.0), Vec2(0.0, -1.0)}};
  Vec2 v(7.0, 7.0);
  EXPECT_FALSE(solve_patience_objective(lines, 2.0, Vec2(1.0, 0.0), 1.0, v));
  EXPECT_EQ(v, Vec2(7.0, 7.0));
}

TEST(Patience, DecaysWhileStuckAndResets) {
  const PatienceParams p;
  double rho = 1.0;
  for (int k = 0; k < 10; ++k) rho = next_patience(rho, 0.1, 1.2, 0.1, p);  // Stuck 1 s.
  EXPECT_NEAR(rho, std::exp(-1.0), 1e-12);
  for (int k = 0; k < 100; ++k) rho = next_patience(rho, 0.1, 1.2, 0.1, p);
  EXPECT_EQ(rho, p.min_patience);
  EXPECT_EQ(next_patience(rho, 0.3, 1.2, 0.1, p), 1.0);  // Above 0.2 * 1.2 = 0.24: calm again.
  EXPECT_EQ(next_patience(0.5, 0.0, 0.0, 0.1, p), 1.0);  // Stop intention: always patient.
}

}  // namespace
}  // namespace porca::models
