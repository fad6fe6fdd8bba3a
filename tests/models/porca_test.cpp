#include "models/porca.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "models/preferred_velocity.h"
#include "models/velocity_obstacle.h"
#include "models/vehicle_footprint.h"

namespace porca::models {
namespace {

TEST(Porca, ExactHeadOnPassesAndArrives) {
  // ORCA freezes here (see orca_test); PORCA's objective makes both detour at speed.
  const Porca porca(PorcaParams{OrcaParams{3.0, 3.0, 10.0, 10}, {}, {}});
  std::vector<Agent> agents(2);
  agents[0].position = Vec2(-5.0, 0.0);
  agents[1].position = Vec2(5.0, 0.0);
  for (Agent& a : agents) {
    a.radius = 0.3;
    a.max_speed = 1.2;
  }
  const std::vector<Vec2> goals = {Vec2(5.0, 0.0), Vec2(-5.0, 0.0)};
  const double dt = 0.1;
  const double free_walk = 10.0 / 1.2;
  ModelWorkspace ws;
  double arrived[2] = {-1.0, -1.0};
  double min_gap = INFINITY;
  for (int k = 1; k <= static_cast<int>(1.5 * free_walk / dt); ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      agents[i].pref_velocity = preferred_velocity_toward(agents[i].position, goals[i], 1.2, dt);
    }
    step_crowd(porca, agents, nullptr, {}, dt, ws);
    min_gap = std::min(min_gap, (agents[0].position - agents[1].position).norm() - 0.6);
    for (std::size_t i = 0; i < 2; ++i) {
      if (arrived[i] < 0 && (agents[i].position - goals[i]).norm() < 1e-3) arrived[i] = k * dt;
    }
  }
  EXPECT_GT(arrived[0], 0.0);
  EXPECT_GT(arrived[1], 0.0);
  EXPECT_LE(arrived[0], 1.5 * free_walk);
  EXPECT_LE(arrived[1], 1.5 * free_walk);
  EXPECT_GT(min_gap, -0.02);  // They pass without walking through each other.
}

TEST(Porca, ResponsibilityScheduleTowardTheVehicle) {
  const ResponsibilityParams r;
  EXPECT_DOUBLE_EQ(r.share(5.0), 0.5);
  EXPECT_DOUBLE_EQ(r.share(1.5), 0.5);
  EXPECT_DOUBLE_EQ(r.share(0.75), 0.725);
  EXPECT_DOUBLE_EQ(r.share(0.0), 0.95);
  EXPECT_DOUBLE_EQ(r.share(-0.1), 0.95);
}

// The pedestrian's measured share: how far its half-plane sits from its own velocity, as a
// fraction of the relative-velocity change u that the pair needs.
double measured_share(const Orca& model, double gap) {
  VehicleAgent vehicle;
  vehicle.length = vehicle.width = 1.0;  // One disc of radius sqrt(0.5), simple geometry.
  vehicle.position = Vec2::Zero();
  vehicle.velocity = Vec2(1.0, 0.0);
  Agent ped;
  ped.radius = 0.3;
  ped.position = Vec2(0.5 + gap + ped.radius, 0.0);  // Ahead of the vehicle's front face.
  ped.velocity = Vec2(-0.5, 0.0);
  ped.pref_velocity = ped.velocity;
  const std::vector<Agent> agents = {ped};
  const std::vector<VehicleAgent> vehicles = {vehicle};
  AgentKdTree tree;
  const std::vector<Vec2> positions = {ped.position};
  tree.build(positions);
  ThreadScratch scratch;
  std::vector<int> previous(10, -1);
  const std::vector<VehicleShape> shapes = {VehicleShape(vehicle)};
  model.build_constraints(CrowdView{agents, nullptr, vehicles}, shapes, 0, 0.1, NeighborIndex{tree},
                          previous, scratch);
  EXPECT_EQ(scratch.lines.size(), 1u);
  std::array<FootprintDisc, kMaxFootprintDiscs> discs;
  vehicle_discs(vehicle, discs);
  const AgentConstraint full = agent_constraint(ped.position, ped.velocity, ped.radius,
                                                discs[0].center, vehicle.velocity,
                                                discs[0].radius, 3.0, 0.1, 1.0);
  const Vec2 n = full.u.normalized();
  return dot(scratch.lines[0].point - ped.velocity, n) / full.u.norm();
}

TEST(Porca, PedestrianShareFollowsTheSchedule) {
  const Porca porca;
  const Orca orca;
  const ResponsibilityParams r;
  for (const double gap : {3.0, 1.5, 1.2, 0.9, 0.6, 0.3, 0.05}) {
    EXPECT_NEAR(measured_share(porca, gap), r.share(gap), 1e-9) << "gap " << gap;
    EXPECT_NEAR(measured_share(orca, gap), 0.5, 1e-9) << "gap " << gap;
  }
}

TEST(Porca, StuckPedestrianLosesPatienceThenRecovers) {
  // A pedestrian walled in by a hard obstacle line cannot move: patience decays to rho_min.
  const Porca porca;
  const std::vector<Polygon> wall = {{Vec2(0.31, -5), Vec2(1, -5), Vec2(1, 5), Vec2(0.31, 5)}};
  const ObstacleSet obstacles(wall);
  std::vector<Agent> agents(1);
  agents[0].pref_velocity = Vec2(1.2, 0.0);
  ModelWorkspace ws;
  std::vector<AgentUpdate> out(1);
  for (int k = 0; k < 40; ++k) {
    porca.compute(CrowdView{agents, &obstacles, {}}, 0.1, out, ws);
    agents[0].patience = out[0].patience;
    agents[0].velocity = out[0].velocity;
  }
  // Sliding along the wall at speed is allowed, so the pedestrian is not stuck: patience 1.
  EXPECT_EQ(agents[0].patience, 1.0);
  EXPECT_GT(agents[0].velocity.norm(), 1.0);

  // Now boxed in on every side.
  const std::vector<Polygon> box = {
      {Vec2(0.31, -5), Vec2(1, -5), Vec2(1, 5), Vec2(0.31, 5)},
      {Vec2(-1, -5), Vec2(-0.31, -5), Vec2(-0.31, 5), Vec2(-1, 5)},
      {Vec2(-0.3, 0.31), Vec2(0.3, 0.31), Vec2(0.3, 1), Vec2(-0.3, 1)},
      {Vec2(-0.3, -1), Vec2(0.3, -1), Vec2(0.3, -0.31), Vec2(-0.3, -0.31)}};
  const ObstacleSet boxed(box);
  agents[0] = Agent{};
  agents[0].pref_velocity = Vec2(1.2, 0.0);
  for (int k = 0; k < 40; ++k) {
    porca.compute(CrowdView{agents, &boxed, {}}, 0.1, out, ws);
    agents[0].patience = out[0].patience;
    agents[0].velocity = out[0].velocity;
  }
  EXPECT_LT(agents[0].velocity.norm(), 0.24);
  EXPECT_EQ(agents[0].patience, porca.porca_params().patience.min_patience);
}

TEST(Porca, StopIntentionKeepsFullPatienceAndStaysPut) {
  const Porca porca;
  std::vector<Agent> agents(1);
  ModelWorkspace ws;
  step_crowd(porca, agents, nullptr, {}, 0.1, ws);
  EXPECT_EQ(agents[0].velocity, Vec2::Zero());
  EXPECT_EQ(agents[0].patience, 1.0);
}

TEST(Porca, StandingPedestrianStepsAsideForTheVehicle) {
  const Porca porca;
  std::vector<Agent> agents(1);
  agents[0].position = Vec2(0.0, 0.1);
  VehicleAgent vehicle;
  vehicle.position = Vec2(-3.0, 0.0);
  vehicle.velocity = Vec2(1.0, 0.0);
  ModelWorkspace ws;
  for (int k = 0; k < 30; ++k) {
    std::vector<VehicleAgent> vehicles = {vehicle};
    step_crowd(porca, agents, nullptr, vehicles, 0.1, ws);
    vehicle.position += vehicle.velocity * 0.1;
  }
  EXPECT_GT(agents[0].position.y(), 0.3);  // Moved off the vehicle's line, to the free side.
}

}  // namespace
}  // namespace porca::models
