// The baseline speed planners: Reactive's thresholds, Dynamic-Hybrid-A*'s yielding.
#include <cmath>
#include <limits>
#include <type_traits>

#include <gtest/gtest.h>

#include "planners/dynamic_hybrid_astar.h"
#include "planners/reactive.h"
#include "planners/registry.h"
#include "planners/trial_setup.h"
#include "sim/trial.h"
#include "sim_test_util.h"

namespace porca::testing {
namespace {

using nlohmann::json;

// A context shares its compiled scenario; a spec must be compiled first (no reference to dangle).
static_assert(!std::is_constructible_v<planners::ScenarioContext, const sim::Scenario&>);
static_assert(std::is_constructible_v<planners::ScenarioContext, sim::ScenarioPtr>);

sim::Observation straight_observation(const sim::Path& path, double speed) {
  sim::Observation obs;
  obs.vehicle = {{0, 0}, 0.0};
  obs.speed = speed;
  obs.path = &path;
  obs.path_arc = 0.0;
  return obs;
}

TEST(Reactive, ThresholdsDecideTheAction) {
  const sim::Path path({{0, 0}, {30, 0}});
  sim::VehicleSpec veh;  // 1.54 x 0.87
  planners::ReactiveParams params;  // 2 and 4 m
  planners::Reactive reactive(veh, params);
  Rng rng(0);
  const auto action_with_pedestrian_at = [&](sim::Vec2 p) {
    auto obs = straight_observation(path, 0.5);
    obs.pedestrians.push_back({1, p, {0, 0}, 0.3});
    return reactive.decide(obs, rng).action;
  };
  // Front of the vehicle at x = 0.77; D = x - 0.77 - 0.3.
  EXPECT_EQ(action_with_pedestrian_at({0.77 + 0.3 + 1.5, 0}), sim::SpeedAction::kDecelerate);
  EXPECT_EQ(action_with_pedestrian_at({0.77 + 0.3 + 3.0, 0.2}), sim::SpeedAction::kMaintain);
  EXPECT_EQ(action_with_pedestrian_at({0.77 + 0.3 + 5.0, -0.2}), sim::SpeedAction::kAccelerate);
  // Behind the vehicle, or outside the corridor: nobody ahead.
  EXPECT_EQ(action_with_pedestrian_at({-2.0, 0}), sim::SpeedAction::kAccelerate);
  EXPECT_EQ(action_with_pedestrian_at({2.0, 0.435 + 0.3 + 0.5 + 0.1}), sim::SpeedAction::kAccelerate);
  EXPECT_EQ(action_with_pedestrian_at({2.0, 0.435 + 0.3 + 0.5 - 0.1}), sim::SpeedAction::kDecelerate);
  auto obs = straight_observation(path, 0.5);
  EXPECT_TRUE(std::isinf(planners::nearest_ahead_distance(obs, veh, params)));
}

TEST(Reactive, WaitsForeverInTheStationaryCrowd) {
  const auto s = *sim::load_scenario(sim::resolve_scenario_path("stationary_crowd"));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto r = planners::run_named_trial(sim::compile(s), "reactive", {}, seed);
    EXPECT_FALSE(r.reached_goal) << seed;
    EXPECT_EQ(r.collisions, 0) << seed;
  }
}

/// Speeds of a Dynamic-Hybrid-A* trial against `pedestrians` (moving at constant velocity).
std::vector<double> speeds_against(const json& pedestrians, int* collisions) {
  json j = corridor_json(json::parse(R"({"model": "const-vel", "noise": 0})"));
  j["crowd"]["pedestrians"] = pedestrians;
  j["vehicle"]["start_speed"] = 1.0;
  const auto s = scenario_from(j);
  std::string trace;
  const auto r = planners::run_named_trial(sim::compile(s), "dynamic-hybrid-astar", {}, 1, &trace);
  *collisions = r.collisions;
  std::vector<double> v;
  const json t = json::parse(trace);
  for (const auto& step : t["steps"]) v.push_back(step["vehicle"]["speed"]);
  return v;
}

TEST(DynamicHybridAStar, StopsForPedestriansCrossingInFront) {
  // A row of five walking across the path at 0.4 m/s, 3.5 m wide: no way around in time.
  json row = json::array();
  for (const double x : {4.4, 5.1, 5.8, 6.5, 7.2}) {
    row.push_back({{"position", {x, -2}}, {"velocity", {0, 0.4}}, {"intention", "stop"}, {"max_speed", 1}});
  }
  int collisions = -1;
  const auto v = speeds_against(row, &collisions);
  EXPECT_EQ(collisions, 0);
  EXPECT_LT(*std::min_element(v.begin(), v.end()), 0.05);
  EXPECT_GT(v.back(), 0.5);  // and drives on once they have passed
}

TEST(DynamicHybridAStar, PassesAPedestrianWalkingAway) {
  int collisions = -1;
  const auto v = speeds_against(
      json::parse(R"([{"position": [6, 1.2], "velocity": [0, 1.0], "intention": "stop", "max_speed": 1}])"),
      &collisions);
  EXPECT_EQ(collisions, 0);
  EXPECT_GE(*std::min_element(v.begin() + 1, v.end()), 0.65);
}

TEST(Planners, EveryPlannerButConstSpeedKeepsOffARecordedVehicleInTheWay) {
  // A recorded car stands across the corridor at x = 8 (planners see it in Observation::vehicles);
  // the pedestrian is far off. Const-Speed drives into it; the others stop or steer around.
  auto j = corridor_json(nlohmann::json::parse(R"({"model": "pref-vel", "noise": 0,
    "pedestrians": [{"position": [2, 6], "intention": "stop"}]})"));
  j["simulation"]["time_limit"] = 12;  // the car is reached after about 8 s
  j["recording"] = nlohmann::json::parse(R"({"source": {"file": "test"}, "human_travel_time_s": 20,
    "vehicle_track": [[0, 0, 0, 0, 0], [20, 16, 0, 0, 0.8]],
    "vehicles": [{"id": 7, "length": 2, "width": 1, "track": [[0, 8, 0, 1.5708, 0], [100, 8, 0, 1.5708, 0]]}]})");
  const auto s = scenario_from(j);
  for (const auto& name : planners::planner_names()) {
    const auto r = planners::run_named_trial(sim::compile(s), name, {}, 3);
    if (name == "const-speed") {
      EXPECT_EQ(r.vehicle_contacts, 1) << name;
    } else {
      EXPECT_EQ(r.vehicle_contacts, 0) << name;
    }
  }
}

}  // namespace
}  // namespace porca::testing
