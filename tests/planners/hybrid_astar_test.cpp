// Hybrid A*: paths around obstacles, never colliding or over the steering limit, "no path" for an
// enclosed goal, and an admissible heuristic.
#include <cmath>

#include <gtest/gtest.h>

#include "planners/path/dubins.h"
#include "planners/path/hybrid_astar.h"
#include "core/input_error.h"
#include "core/rng.h"
#include "sim_test_util.h"

namespace porca::testing {
namespace {

using nlohmann::json;
using planners::HybridAStar;

json map_json(const json& obstacles, const json& start, const json& goal, double size = 20.0) {
  json j = corridor_json(json::parse(R"({"pedestrians": [{"position": [0.5, 0.5], "intention": "stop"}]})"));
  j["world"]["bounds"] = json::array({json::array({0, 0}), json::array({size, size})});
  j["world"]["obstacles"] = obstacles;
  j["goals"] = json::array();
  j["vehicle"]["start"] = {{"position", start}, {"heading", 0}};
  j["vehicle"]["goal"] = goal;
  j["path"] = "plan";
  j["crowd"]["pedestrians"][0]["position"] = json::array({size - 0.5, size - 0.5});
  return j;
}

/// The path stays clear and within the steering limit.
void expect_drivable(const HybridAStar& astar, const planners::PathPlan& plan) {
  ASSERT_TRUE(plan.found);
  const double max_curvature = 1.0 / astar.turning_radius();
  for (std::size_t i = 1; i < plan.poses.size(); ++i) {
    const auto& a = plan.poses[i - 1];
    const auto& b = plan.poses[i];
    ASSERT_TRUE(astar.pose_free(b)) << i;
    const double chord = (b.position - a.position).norm();
    if (chord < 1e-6) continue;
    const double dh = std::fabs(std::remainder(b.heading - a.heading, 2.0 * M_PI));
    // The arc through both poses is longer than its chord.
    const double ds = dh > 1e-9 ? chord * (0.5 * dh) / std::sin(0.5 * dh) : chord;
    // The final point is the goal itself; its heading is copied.
    EXPECT_LE(dh / ds, max_curvature * (1.0 + 1e-6) + 1e-9) << i;
  }
}

TEST(HybridAStar, GoesAroundAnObstacleThatBlocksTheStraightLine) {
  const auto s = scenario_from(map_json(json::parse("[[[8, 5], [12, 5], [12, 15], [8, 15]]]"),
                                        json::array({2, 10}), json::array({18, 10})));
  const HybridAStar astar(sim::compile(s));
  // The straight line collides.
  bool straight_hits = false;
  for (double x = 2; x <= 18; x += 0.2) straight_hits |= !astar.pose_free({{x, 10}, 0.0});
  ASSERT_TRUE(straight_hits);
  const auto plan = astar.plan(s.vehicle.start);
  expect_drivable(astar, plan);
  EXPECT_GT(plan.length_m, 16.0 + 1.0);
  EXPECT_LT((plan.poses.back().position - s.vehicle.goal).norm(), 1e-6);
}

TEST(HybridAStar, RandomMapsGiveDrivablePathsAndAnAdmissibleHeuristic) {
  Rng rng(42);
  int found = 0;
  for (int trial = 0; trial < 30; ++trial) {
    json obstacles = json::array();
    for (int k = 0; k < 4; ++k) {
      const double x = rng.uniform(4, 14), y = rng.uniform(2, 16);
      const double w = rng.uniform(1, 3), h = rng.uniform(1, 3);
      obstacles.push_back(json::parse("[[" + std::to_string(x) + "," + std::to_string(y) + "],[" +
                                      std::to_string(x + w) + "," + std::to_string(y) + "],[" +
                                      std::to_string(x + w) + "," + std::to_string(y + h) + "],[" +
                                      std::to_string(x) + "," + std::to_string(y + h) + "]]"));
    }
    json j = map_json(obstacles, json::array({2, rng.uniform(2, 18)}), json::array({18.5, rng.uniform(2, 18)}));
    sim::Scenario s;
    try {
      s = scenario_from(j);
    } catch (const InputError&) {
      continue;  // goal or start inside an obstacle: not a test case
    }
    const HybridAStar astar(sim::compile(s));
    if (!astar.pose_free(s.vehicle.start)) continue;
    const auto plan = astar.plan(s.vehicle.start);
    if (!plan.found) continue;
    ++found;
    expect_drivable(astar, plan);
    // The heuristic never exceeds the cost of a path the search found (so neither the optimum's
    // cost, which is no larger), from the start and from every pose along the way.
    EXPECT_LE(astar.heuristic(s.vehicle.start), plan.cost + 1e-9);
    double travelled = 0.0;
    for (std::size_t i = 1; i < plan.poses.size(); ++i) {
      travelled += (plan.poses[i].position - plan.poses[i - 1].position).norm();
      EXPECT_LE(astar.heuristic(plan.poses[i]), plan.length_m - travelled + 1e-6) << i;
    }
  }
  EXPECT_GE(found, 15);
}

TEST(HybridAStar, EnclosedGoalGivesNoPath) {
  // A closed ring of four walls around the goal: the 2-D heuristic already knows.
  const auto ring = json::parse(R"([
      [[10, 10], [16, 10], [16, 11], [10, 11]],
      [[15, 11], [16, 11], [16, 16], [15, 16]],
      [[10, 15], [15, 15], [15, 16], [10, 16]],
      [[10, 11], [11, 11], [11, 15], [10, 15]]])");
  const auto s = scenario_from(map_json(ring, json::array({3, 3}), json::array({13, 13})));
  EXPECT_FALSE(HybridAStar(sim::compile(s)).plan(s.vehicle.start).found);
}

TEST(HybridAStar, AGapNarrowerThanTheVehicleGivesNoPathAfterSearchingEverything) {
  // The same ring with a 1 m gap: open on the 2-D grid, too narrow for the 0.87 m footprint.
  const auto ring = json::parse(R"([
      [[10, 10], [16, 10], [16, 11], [10, 11]],
      [[15, 11], [16, 11], [16, 16], [15, 16]],
      [[10, 15], [15, 15], [15, 16], [10, 16]],
      [[10, 11], [11, 11], [11, 12.5], [10, 12.5]],
      [[10, 13.5], [11, 13.5], [11, 15], [10, 15]]])");
  const auto s = scenario_from(map_json(ring, json::array({3, 3}), json::array({13, 13})));
  const auto plan = HybridAStar(sim::compile(s)).plan(s.vehicle.start);
  EXPECT_FALSE(plan.found);
  EXPECT_GT(plan.nodes, 1000);  // it searched, and stopped when nothing was left
}

TEST(Dubins, TurnThenStraightMatchesGeometry) {
  // Straight ahead: no arc.
  const auto p = planners::turn_then_straight({{0, 0}, 0.0}, {10, 0}, 2.0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->arc, 0.0, 1e-12);
  EXPECT_NEAR(p->straight, 10.0, 1e-12);
  // Straight behind at distance d >> R: a half turn and most of the way back.
  const auto q = planners::turn_then_straight({{0, 0}, 0.0}, {-20, 0}, 1.0);
  ASSERT_TRUE(q);
  EXPECT_GT(q->length(), 20.0);
  EXPECT_LT(q->length(), 20.0 + M_PI * 1.0 + 0.1);
  // The sampled path ends on the goal.
  const auto pts = planners::sample({{0, 0}, 0.3}, *planners::turn_then_straight({{0, 0}, 0.3}, {3, 7}, 1.5), 1.5, 0.1);
  EXPECT_LT((pts.back().position - sim::Vec2(3, 7)).norm(), 1e-9);
  // Inside a turning circle there is no turn-then-straight path to the side of that circle.
  EXPECT_FALSE(planners::turn_then_straight({{0, 0}, 0.0}, {0, 1.0}, 2.0));
}

}  // namespace
}  // namespace porca::testing
