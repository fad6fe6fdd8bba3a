// The comfort, social and safety metrics on hand-made input with known answers: the arithmetic
// (measures.h) on sequences written here, and each meter on a world built here whose answer
// follows from its geometry.
#include "sim/measures.h"

#include <cmath>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/trial.h"
#include "sim_test_util.h"

namespace porca::testing {
namespace {

using json = nlohmann::json;

TEST(Measures, AccelerationJerkAndStopsOfAKnownSpeedProfile) {
  // Speeds 0 -> 1/3 -> 2/3 -> 2/3 -> 1/3 -> 0 at periods of 1/3 s: accelerations 1, 1, 0, -1, -1.
  sim::ComfortMeasure m(0.0);
  for (const double v : {1.0 / 3, 2.0 / 3, 2.0 / 3, 1.0 / 3, 0.0}) m.period(v, 1.0 / 3);
  EXPECT_NEAR(*m.accel_rms(), std::sqrt(4.0 / 5), 1e-12);
  EXPECT_NEAR(*m.accel_max(), 1.0, 1e-12);
  // Jerks (a_k - a_{k-1}) / (1/3): 0, -3, -3, 0.
  EXPECT_NEAR(*m.jerk_rms(), std::sqrt(18.0 / 4), 1e-12);
  EXPECT_NEAR(*m.jerk_max(), 3.0, 1e-12);
  EXPECT_EQ(m.stops(), 1);
  sim::ComfortMeasure none(0.0);
  EXPECT_FALSE(none.accel_rms());
  EXPECT_FALSE(none.jerk_rms());
}

TEST(Measures, SteeringRateAndStandingTime) {
  sim::ComfortMeasure m(0.0);
  for (const double a : {0.0, 0.1, 0.1, -0.1}) m.steering(a, 0.1);  // rates 1, 0, 2 rad/s
  EXPECT_NEAR(*m.steering_rate_rms(), std::sqrt(5.0 / 3), 1e-12);
  EXPECT_NEAR(*m.steering_rate_max(), 2.0, 1e-12);
  for (const double v : {0.0, 0.04, 0.3, 0.05}) m.step(v, 0.25);
  EXPECT_NEAR(m.standing_s(), 0.75, 1e-12);
}

TEST(Measures, TimeToContactAgainstTheFootprintIsExact) {
  const double hl = 1.0, hw = 0.5, r = 0.25;
  // Head on: the disc's edge meets the front edge at x = 1.25.
  EXPECT_NEAR(*sim::time_to_contact(hl, hw, {5, 0}, {-1, 0}, r, 10), 3.75, 1e-12);
  // Passing 2 m to the side: never.
  EXPECT_FALSE(sim::time_to_contact(hl, hw, {5, 2}, {-1, 0}, r, 10));
  // Grazing the front corner (1, 0.5): (x - 1)^2 + 0.1^2 = r^2.
  EXPECT_NEAR(*sim::time_to_contact(hl, hw, {3, 0.6}, {-1, 0}, r, 10), 3 - (1 + std::sqrt(0.0525)), 1e-12);
  // Overlapping now; beyond the horizon; moving away.
  EXPECT_EQ(*sim::time_to_contact(hl, hw, {1.1, 0}, {1, 0}, r, 10), 0.0);
  EXPECT_FALSE(sim::time_to_contact(hl, hw, {50, 0}, {-1, 0}, r, 10));
  EXPECT_FALSE(sim::time_to_contact(hl, hw, {5, 0}, {1, 0}, r, 10));
}

/// The corridor with one person standing (replayed: they never move, never react) at (8, y).
sim::TrialResult drive_past(double y, double speed = 0.5) {
  const json crowd = json::parse(R"({"noise": 0, "pedestrians": [{"track": [[0, 8, )" + std::to_string(y) +
                                 R"(], [400, 8, )" + std::to_string(y) + R"(]], "intention": "stop"}]})");
  auto j = corridor_json(crowd);
  j["simulation"]["time_limit"] = 100;
  const auto s = scenario_from(j);
  FixedSpeed planner(speed);
  return sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 1);
}

std::optional<double> measure(const sim::TrialResult& r, const std::string& name) {
  for (const auto& [n, v] : r.measures) {
    if (n == name) return v;
  }
  ADD_FAILURE() << "no measure " << name;
  return std::nullopt;
}

TEST(Meters, TimeInPersonalSpaceIsTheFootprintsPassThroughIt) {
  // Footprint 1.54 x 0.87 m passing a 0.3 m person 1.5 m off its axis at 0.5 m/s: the body is
  // within 1.2 m of the footprint while |dx| < 0.77 + sqrt(1.5^2 - (1.5 - 0.435)^2).
  const auto r = drive_past(1.5);
  ASSERT_TRUE(r.reached_goal);
  const double expected = 2 * (0.77 + std::sqrt(1.5 * 1.5 - std::pow(1.5 - 0.435, 2))) / 0.5;
  EXPECT_NEAR(*measure(r, "personal_space_s"), expected, 2.0 / 3);  // two planner periods
  EXPECT_EQ(*measure(r, "intimate_space_s"), 0.0);                  // 0.765 m at the closest
  EXPECT_FALSE(measure(r, "min_ttc_s"));                            // never on a collision course
  EXPECT_EQ(*measure(r, "forced_path_changes"), 0.0);               // a replayed person sees nobody
  EXPECT_FALSE(measure(r, "contact_speed_max"));
  // Constant 0.5 m/s after the first period: one acceleration of 1.5 m/s^2, then none.
  EXPECT_NEAR(*measure(r, "accel_max"), 1.5, 1e-9);
  EXPECT_EQ(*measure(r, "stops"), 0.0);
  EXPECT_FALSE(measure(r, "human_accel_rms"));  // no recorded drive here
}

TEST(Meters, DrivingThroughAStandingPersonIsADeepCollisionAtTheDrivingSpeed) {
  const auto r = drive_past(0.0);
  ASSERT_GE(r.collisions, 1);
  EXPECT_EQ(*measure(r, "collided_5mm"), 1.0);
  EXPECT_EQ(*measure(r, "collided_10mm"), 1.0);
  EXPECT_NEAR(*measure(r, "contact_speed_max"), 0.5, 1e-12);
  EXPECT_EQ(*measure(r, "min_ttc_s"), 0.0);
  EXPECT_GT(*measure(r, "intimate_space_s"), 0.0);
}

TEST(Meters, AShallowTouchIsAContactButNotADeepCollision) {
  // 3 mm of overlap at the closest: 0.3 + 0.435 - 0.003 off the axis.
  const auto r = drive_past(0.732);
  ASSERT_GE(r.contacts, 1);
  EXPECT_EQ(*measure(r, "collided_5mm"), 0.0);
  EXPECT_EQ(*measure(r, "collided_10mm"), 0.0);
}

TEST(Meters, APersonWhoStepsAsideForTheVehicleIsAForcedPathChange) {
  // One PORCA walker heading down the corridor into the oncoming vehicle.
  auto j = corridor_json(json::parse(R"({"model": "porca", "noise": 0,
      "pedestrians": [{"position": [14, 0.2], "intention": 0}]})"));
  const auto s = scenario_from(j);
  FixedSpeed planner(0.5);
  const auto r = sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 1);
  EXPECT_EQ(*measure(r, "forced_path_changes"), 1.0);
  EXPECT_GT(*measure(r, "personal_space_s"), 0.0);
}

}  // namespace
}  // namespace porca::testing
