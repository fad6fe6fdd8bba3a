#include "models/linear_program.h"

#include <gtest/gtest.h>

#include <vector>

namespace porca::models {
namespace {

// A half-plane {v : v.x <= c} has direction (0, 1) (permitted side to the left of +y is -x).
Line max_x(double c) { return Line{Vec2(c, 0.0), Vec2(0.0, 1.0)}; }
Line min_x(double c) { return Line{Vec2(c, 0.0), Vec2(0.0, -1.0)}; }
Line max_y(double c) { return Line{Vec2(0.0, c), Vec2(-1.0, 0.0)}; }

TEST(LinearProgram, UnconstrainedReturnsPreferredInsideDisc) {
  Vec2 v;
  LpScratch s;
  EXPECT_TRUE(solve_orca_velocity({}, 0, 2.0, Vec2(1.0, 0.5), v, s));
  EXPECT_EQ(v, Vec2(1.0, 0.5));
}

TEST(LinearProgram, PreferredOutsideDiscIsClampedToTheDisc) {
  Vec2 v;
  LpScratch s;
  solve_orca_velocity({}, 0, 1.0, Vec2(3.0, 4.0), v, s);
  EXPECT_NEAR(v.x(), 0.6, 1e-15);
  EXPECT_NEAR(v.y(), 0.8, 1e-15);
}

TEST(LinearProgram, FeasibleProjectsOntoTheViolatedLine) {
  const std::vector<Line> lines = {max_x(0.5)};
  Vec2 v;
  LpScratch s;
  EXPECT_TRUE(solve_orca_velocity(lines, 0, 2.0, Vec2(1.0, 0.3), v, s));
  EXPECT_NEAR(v.x(), 0.5, 1e-15);
  EXPECT_NEAR(v.y(), 0.3, 1e-15);
}

TEST(LinearProgram, FeasibleCornerOfTwoLines) {
  const std::vector<Line> lines = {max_x(0.5), max_y(0.2)};
  Vec2 v;
  LpScratch s;
  EXPECT_TRUE(solve_orca_velocity(lines, 0, 2.0, Vec2(1.0, 1.0), v, s));
  EXPECT_NEAR(v.x(), 0.5, 1e-15);
  EXPECT_NEAR(v.y(), 0.2, 1e-15);
}

TEST(LinearProgram, SegmentClippedByTheSpeedDisc) {
  const std::vector<Line> lines = {max_x(0.6)};
  Vec2 v;
  LpScratch s;
  EXPECT_TRUE(solve_orca_velocity(lines, 0, 1.0, Vec2(2.0, 2.0), v, s));
  EXPECT_NEAR(v.x(), 0.6, 1e-12);
  EXPECT_NEAR(v.y(), 0.8, 1e-12);
}

TEST(LinearProgram, InfeasibleMinimisesTheLargestViolation) {
  // v.x <= -0.5 and v.x >= 0.5 cannot both hold: the least-violation point is x = 0, and among
  // those the LP3 direction-optimisation leaves y where the bisector search puts it.
  const std::vector<Line> lines = {max_x(-0.5), min_x(0.5)};
  Vec2 v;
  LpScratch s;
  EXPECT_FALSE(solve_orca_velocity(lines, 0, 2.0, Vec2(1.0, 0.0), v, s));
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  EXPECT_NEAR(lines[0].violation(v), lines[1].violation(v), 1e-12);
}

TEST(LinearProgram, InfeasibleKeepsHardLinesHard) {
  // The hard line v.x <= -0.5 must hold; the soft v.x >= 0.5 absorbs all the violation.
  const std::vector<Line> lines = {max_x(-0.5), min_x(0.5)};
  Vec2 v;
  LpScratch s;
  EXPECT_FALSE(solve_orca_velocity(lines, 1, 2.0, Vec2(1.0, 0.0), v, s));
  EXPECT_LE(lines[0].violation(v), 1e-12);
  EXPECT_NEAR(v.x(), -0.5, 1e-12);
}

TEST(LinearProgram, Lp2ReportsTheFailingLine) {
  const std::vector<Line> lines = {max_y(5.0), max_x(-0.5), min_x(0.5)};
  Vec2 v;
  EXPECT_EQ(solve_lp2(lines, 2.0, Vec2(1.0, 0.0), false, v), 2u);
}

TEST(LinearProgram, LineOutsideTheDiscIsInfeasible) {
  const std::vector<Line> lines = {max_x(-3.0)};
  Vec2 v;
  EXPECT_EQ(solve_lp2(lines, 1.0, Vec2(0.0, 0.0), false, v), 0u);
}

}  // namespace
}  // namespace porca::models
