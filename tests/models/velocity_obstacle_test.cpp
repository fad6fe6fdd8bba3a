#include "models/velocity_obstacle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace porca::models {
namespace {

// A at the origin, B at (4, 0), combined radius 1 (0.5 + 0.5), horizon 2 s.
AgentConstraint vo(const Vec2& relative_velocity, double responsibility = 0.5) {
  return agent_constraint(Vec2::Zero(), relative_velocity, 0.5, Vec2(4.0, 0.0), Vec2::Zero(), 0.5,
                          2.0, 0.1, responsibility);
}

TEST(AgentConstraint, CutoffCircle) {
  // w = v - p/tau = (-0.1, 0): inside the cut-off disc's shadow, projected onto the circle.
  const AgentConstraint c = vo(Vec2(1.9, 0.0));
  ASSERT_EQ(c.region, VoRegion::kCutoffCircle);
  EXPECT_NEAR(c.u.x(), -0.4, 1e-12);
  EXPECT_NEAR(c.u.y(), 0.0, 1e-12);
  EXPECT_NEAR(c.line.direction.x(), 0.0, 1e-12);
  EXPECT_NEAR(c.line.direction.y(), 1.0, 1e-12);
  EXPECT_NEAR(c.line.point.x(), 1.7, 1e-12);  // v + u/2: the constraint is v.x <= 1.7.
  EXPECT_GT(c.line.violation(Vec2(1.8, 0.0)), 0.0);
  EXPECT_LT(c.line.violation(Vec2(1.6, 0.0)), 0.0);
}

TEST(AgentConstraint, LeftLeg) {
  const Vec2 v(3.0, 0.6);
  const AgentConstraint c = vo(v);
  ASSERT_EQ(c.region, VoRegion::kLeftLeg);
  const Vec2 leg(std::sqrt(15.0) / 4.0, 0.25);  // Tangent from the origin to the unit disc at 4.
  EXPECT_NEAR(c.line.direction.x(), leg.x(), 1e-12);
  EXPECT_NEAR(c.line.direction.y(), leg.y(), 1e-12);
  EXPECT_NEAR(dot(c.u, leg), 0.0, 1e-12);         // u is perpendicular to the leg ...
  EXPECT_NEAR(det(leg, v + c.u), 0.0, 1e-12);     // ... and lands on it.
  EXPECT_GT(det(leg, c.u), 0.0);                  // Pushes v to the left, out of the cone.
}

TEST(AgentConstraint, RightLeg) {
  const Vec2 v(3.0, -0.6);
  const AgentConstraint c = vo(v);
  ASSERT_EQ(c.region, VoRegion::kRightLeg);
  const Vec2 leg(std::sqrt(15.0) / 4.0, -0.25);
  EXPECT_NEAR(c.line.direction.x(), -leg.x(), 1e-12);
  EXPECT_NEAR(c.line.direction.y(), -leg.y(), 1e-12);
  EXPECT_NEAR(det(leg, v + c.u), 0.0, 1e-12);
  EXPECT_LT(det(leg, c.u), 0.0);
}

TEST(AgentConstraint, ExactTieTakesTheRightLeg) {
  EXPECT_EQ(vo(Vec2(3.0, 0.0)).region, VoRegion::kRightLeg);
}

TEST(AgentConstraint, OutsideTheConeStillConstrains) {
  // A velocity that is already safe gives a half-plane that permits it.
  const AgentConstraint c = vo(Vec2(0.0, 1.0));
  EXPECT_LE(c.line.violation(Vec2(0.0, 1.0)), 0.0);
}

TEST(AgentConstraint, CollisionUsesTheTimeStep) {
  // Overlapping (distance 0.5 < 1): cut-off circle of radius r/dt = 10 around p/dt = (5, 0).
  const AgentConstraint c = agent_constraint(Vec2::Zero(), Vec2::Zero(), 0.5, Vec2(0.5, 0.0),
                                             Vec2::Zero(), 0.5, 2.0, 0.1, 0.5);
  ASSERT_EQ(c.region, VoRegion::kCollision);
  EXPECT_NEAR(c.u.x(), -5.0, 1e-12);
  EXPECT_NEAR(c.u.y(), 0.0, 1e-12);
  EXPECT_NEAR(c.line.point.x(), -2.5, 1e-12);  // Back off by half of the separation speed.
}

TEST(AgentConstraint, CoincidentAgentsAtTheSameVelocityGiveNoConstraint) {
  const AgentConstraint c = agent_constraint(Vec2(1.0, 1.0), Vec2(0.3, 0.0), 0.3, Vec2(1.0, 1.0),
                                             Vec2(0.3, 0.0), 0.3, 3.0, 0.1, 0.5);
  EXPECT_EQ(c.region, VoRegion::kUndefined);
  // Coincident but moving apart is defined: w = relative velocity.
  const AgentConstraint d = agent_constraint(Vec2(1.0, 1.0), Vec2(0.3, 0.0), 0.3, Vec2(1.0, 1.0),
                                             Vec2(-0.3, 0.0), 0.3, 3.0, 0.1, 0.5);
  EXPECT_EQ(d.region, VoRegion::kCollision);
  EXPECT_TRUE(std::isfinite(d.line.point.x()) && std::isfinite(d.line.direction.y()));
}

TEST(AgentConstraint, ResponsibilityScalesTheShare) {
  const Vec2 v(1.9, 0.0);
  for (const double r : {0.0, 0.25, 0.5, 0.95, 1.0}) {
    const AgentConstraint c = vo(v, r);
    EXPECT_NEAR((c.line.point - v).x(), r * c.u.x(), 1e-12);
  }
}

// A 1 x 1 box from x = 1 to 2, counter-clockwise.
ObstacleSet box() {
  const std::vector<Polygon> polygons = {
      {Vec2(1.0, -0.5), Vec2(2.0, -0.5), Vec2(2.0, 0.5), Vec2(1.0, 0.5)}};
  return ObstacleSet(polygons);
}

std::vector<Line> obstacle_lines(const ObstacleSet& set, const Vec2& p, const Vec2& v, double r) {
  std::vector<std::pair<double, int>> neighbors;
  set.query(p, sqr(2.0 * 1.5 + r), neighbors);
  std::vector<Line> lines;
  append_obstacle_lines(set, neighbors, p, v, r, 2.0, lines);
  return lines;
}

TEST(ObstacleLines, HeadingIntoAWallIsForbidden) {
  const ObstacleSet set = box();
  const std::vector<Line> lines = obstacle_lines(set, Vec2::Zero(), Vec2(1.0, 0.0), 0.3);
  ASSERT_FALSE(lines.empty());
  bool forbids = false;
  for (const Line& l : lines) forbids = forbids || l.violation(Vec2(1.0, 0.0)) > 0.0;
  EXPECT_TRUE(forbids);
  for (const Line& l : lines) EXPECT_LE(l.violation(Vec2(-0.5, 0.0)), 0.0);  // Backing off.
}

TEST(ObstacleLines, OnlyTheVisibleSideCounts) {
  const ObstacleSet set = box();
  std::vector<std::pair<double, int>> neighbors;
  set.query(Vec2(0.0, 0.0), sqr(10.0), neighbors);
  // From the left only the left face (from (1,0.5) to (1,-0.5)) faces the agent.
  ASSERT_EQ(neighbors.size(), 1u);
  EXPECT_EQ(set.vertex(neighbors[0].second).point, Vec2(1.0, 0.5));
}

TEST(ObstacleLines, TouchingAnEdgeGivesALineThroughTheOrigin) {
  const ObstacleSet set = box();
  const std::vector<Line> lines = obstacle_lines(set, Vec2(0.8, 0.0), Vec2::Zero(), 0.3);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NEAR(lines[0].point.norm(), 0.0, 1e-15);
  EXPECT_GT(lines[0].violation(Vec2(0.1, 0.0)), 0.0);   // No further in ...
  EXPECT_LE(lines[0].violation(Vec2(-0.1, 0.7)), 0.0);  // ... sliding away is fine.
}

TEST(ObstacleLines, ConvexityOfVertices) {
  // An L-shaped (non-convex) polygon: the inner corner is the only reflex vertex.
  const std::vector<Polygon> polygons = {{Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1),
                                          Vec2(1, 2), Vec2(0, 2)}};
  const ObstacleSet set(polygons);
  int reflex = 0;
  for (std::size_t i = 0; i < set.vertex_count(); ++i) {
    if (!set.vertex(static_cast<int>(i)).convex) {
      ++reflex;
      EXPECT_EQ(set.vertex(static_cast<int>(i)).point, Vec2(1, 1));
    }
  }
  EXPECT_EQ(reflex, 1);
}

}  // namespace
}  // namespace porca::models
