// Table II rows from trial results (bench/summary.h).
#include <cmath>

#include <gtest/gtest.h>

#include "bench/summary.h"

namespace porca::testing {
namespace {

sim::TrialResult trial(bool reached, bool collided, double time, int acc, int dec) {
  sim::TrialResult r;
  r.scenario = "s";
  r.planner = "p";
  r.reached_goal = reached;
  r.collided = collided;
  r.collisions = collided ? 1 : 0;
  r.travel_time_s = time;
  r.accelerations = acc;
  r.decelerations = dec;
  r.min_clearance_m = 0.5;
  return r;
}

TEST(Summary, MetricsCountOnlySuccessfulTrialsAsThePaperDoes) {
  std::vector<sim::TrialResult> v = {trial(true, false, 20, 3, 1), trial(true, true, 30, 5, 5),
                                     trial(false, true, 360, 50, 50), trial(true, false, 40, 0, 0)};
  for (std::size_t i = 0; i < v.size(); ++i) v[i].seed = i;
  const auto s = bench::summarize(v, {{"s", "p"}});
  const auto& row = s["rows"][0];
  EXPECT_EQ(row["trials"], 4);
  EXPECT_EQ(row["successes"], 3);
  EXPECT_DOUBLE_EQ(row["success_rate"]["value"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(row["collision_rate"]["value"].get<double>(), 1.0 / 3.0);  // 1 of 3 successes
  EXPECT_DOUBLE_EQ(row["travel_time_s"]["value"].get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(row["accel_decel"]["value"].get<double>(), (4.0 + 10.0 + 0.0) / 3.0);
  EXPECT_DOUBLE_EQ(row["collision_rate_all_trials"]["value"].get<double>(), 0.5);
  EXPECT_NE(bench::summary_csv(s).find("s,p,4,3,0.75,"), std::string::npos);
}

TEST(Summary, NoSuccessfulTrialGivesEmptyMetricsNotNumbers) {
  const std::vector<sim::TrialResult> v = {trial(false, false, 360, 0, 0), trial(false, true, 360, 1, 1)};
  const auto s = bench::summarize(v, {{"s", "p"}});
  const auto& row = s["rows"][0];
  EXPECT_DOUBLE_EQ(row["success_rate"]["value"].get<double>(), 0.0);
  EXPECT_TRUE(row["collision_rate"]["value"].is_null());
  EXPECT_TRUE(row["travel_time_s"]["value"].is_null());
  EXPECT_TRUE(row["accel_decel"]["value"].is_null());
  const std::string csv = bench::summary_csv(s);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace porca::testing
