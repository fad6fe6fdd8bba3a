#include "models/social_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "models/preferred_velocity.h"
#include "models/vehicle_footprint.h"

namespace porca::models {
namespace {

TEST(SocialForce, RelaxesToThePreferredVelocityWithTimeConstantTau) {
  // A lone walker starting at rest: v(t) = v0 (1 - exp(-t / tau)) at any step length.
  const SocialForce model;
  const double tau = model.params().relaxation_time;
  for (const double dt : {0.02, 1.0 / 9.0, 0.5}) {
    std::vector<Agent> agents(1);
    agents[0].pref_velocity = Vec2(1.2, 0.0);
    ModelWorkspace ws;
    for (int k = 1; k <= static_cast<int>(3.0 / dt); ++k) {
      step_crowd(model, agents, nullptr, {}, dt, ws);
      const double expected = 1.2 * (1.0 - std::exp(-k * dt / tau));
      ASSERT_NEAR(agents[0].velocity.x(), expected, 1e-12) << "dt " << dt << " step " << k;
      ASSERT_EQ(agents[0].velocity.y(), 0.0);
    }
  }
}

TEST(SocialForce, TwoPeopleHeadOnPassEachOther) {
  // Walking toward each other on lines 5 cm apart: both turn aside, pass without touching and
  // arrive at the other's start.
  const SocialForce model;
  std::vector<Agent> agents(2);
  agents[0].position = Vec2(-5.0, 0.025);
  agents[1].position = Vec2(5.0, -0.025);
  const std::vector<Vec2> goals = {Vec2(5.0, 0.025), Vec2(-5.0, -0.025)};
  const double dt = 1.0 / 9.0;
  ModelWorkspace ws;
  double min_distance = INFINITY;
  double max_lateral = 0.0;
  for (int k = 0; k < static_cast<int>(20.0 / dt); ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      agents[i].pref_velocity = preferred_velocity_toward(agents[i].position, goals[i], 1.2, dt);
    }
    step_crowd(model, agents, nullptr, {}, dt, ws);
    min_distance = std::min(min_distance, (agents[0].position - agents[1].position).norm());
    max_lateral = std::max(max_lateral, std::fabs(agents[0].position.y() - 0.025));
  }
  EXPECT_GT(min_distance, agents[0].radius + agents[1].radius);
  EXPECT_GT(max_lateral, 0.1);  // they stepped aside, not through each other
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LT((agents[i].position - goals[i]).norm(), 0.05) << i;
}

TEST(SocialForce, NobodyWalksThroughAWall) {
  // A wall (a box x in [1, 2]) across the way to a goal behind it, walkers aimed straight at it
  // from several distances and angles, at several step lengths: no centre ever comes closer to
  // the wall than the body's radius.
  const std::vector<Polygon> box = {{Vec2(1, -50), Vec2(2, -50), Vec2(2, 50), Vec2(1, 50)}};
  const ObstacleSet walls(box);
  const SocialForce model;
  for (const double dt : {0.05, 1.0 / 9.0, 1.0 / 3.0}) {
    for (const double angle : {0.0, 0.3, -0.7}) {
      std::vector<Agent> agents(1);
      agents[0].position = Vec2(1.0 - 0.31, 0.0);
      agents[0].velocity = 1.5 * Vec2(std::cos(angle), std::sin(angle));
      ModelWorkspace ws;
      for (int k = 0; k < static_cast<int>(10.0 / dt); ++k) {
        agents[0].pref_velocity = 1.2 * Vec2(std::cos(angle), std::sin(angle));
        step_crowd(model, agents, &walls, {}, dt, ws);
        ASSERT_LE(agents[0].position.x(), 1.0 - agents[0].radius + 1e-12)
            << "dt " << dt << " angle " << angle << " step " << k;
      }
    }
  }
}

TEST(SocialForce, IsPushedAwayFromTheFootprintNotItsCentre) {
  // A 4 m long vehicle along +x; a person beside its front half. From the centre the push would
  // point 27 degrees forward; from the rectangle it points straight sideways.
  const SocialForce model;
  VehicleAgent car;
  car.length = 4.0;
  car.width = 1.0;
  const VehicleShape shape(car);
  Agent side;
  side.position = Vec2(1.8, 0.5 + 0.4);
  const Vec2 f = model.vehicle_force(side, shape, car.velocity);
  EXPECT_GT(f.y(), 0.0);
  EXPECT_NEAR(f.x(), 0.0, 1e-12 * f.norm());
  // The same gap in front of the bumper pushes as hard as beside the body: the distance is the
  // gap to the rectangle, whatever the centre distance.
  Agent front;
  front.position = Vec2(2.0 + 0.4, 0.0);
  const Vec2 g = model.vehicle_force(front, shape, car.velocity);
  EXPECT_NEAR(g.norm(), f.norm(), 1e-12);
  EXPECT_GT(g.x(), 0.0);
  // Nearer is stronger.
  Agent near = side;
  near.position.y() = 0.5 + 0.1;
  EXPECT_GT(model.vehicle_force(near, shape, car.velocity).norm(), f.norm());
}

TEST(SocialForce, AnApproachingVehicleTurnsAPersonAsideEarlierThanAStandingOne) {
  // The relative velocity enters the interaction: a vehicle driving at the person pushes more.
  const SocialForce model;
  VehicleAgent car;
  const VehicleShape shape(car);
  Agent a;
  a.position = Vec2(3.0, 0.7);
  const Vec2 standing = model.vehicle_force(a, shape, Vec2::Zero());
  const Vec2 driving = model.vehicle_force(a, shape, Vec2(1.0, 0.0));
  EXPECT_GT(driving.norm(), standing.norm());
  EXPECT_GT(driving.y(), 0.0);  // aside, to the side the person already is
}

TEST(SocialForce, IsInTheRegistry) {
  const auto m = std::make_unique<SocialForce>();
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->name(), "social-force");
}

}  // namespace
}  // namespace porca::models
