// check_regression: bounds that hold, bounds that break, and files that are not what they claim.
#include "bench/regression.h"

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace porca::testing {
namespace {

using nlohmann::json;

json summary_with(double success, double collision) {
  return json{{"rows", json::array({json{{"scenario", "s"},
                                         {"planner", "p"},
                                         {"success_rate", {{"value", success}}},
                                         {"collision_rate", {{"value", collision}}}}})}};
}

json thresholds(json row) {
  row["scenario"] = "s";
  row["planner"] = "p";
  return json{{"rows", json::array({row})}};
}

TEST(Regression, BoundsThatHoldPass) {
  const auto r = bench::check_regression(summary_with(0.95, 0.02), "sum.json",
                                         thresholds({{"min_success_rate", 0.9}, {"max_collision_rate", 0.05}}),
                                         "thr.json");
  EXPECT_EQ(r.checked, 1);
  EXPECT_TRUE(r.failures.empty());
}

TEST(Regression, EachBrokenBoundIsOneFailure) {
  const auto r = bench::check_regression(summary_with(0.85, 0.10), "sum.json",
                                         thresholds({{"min_success_rate", 0.9}, {"max_collision_rate", 0.05}}),
                                         "thr.json");
  ASSERT_EQ(r.failures.size(), 2u);
  EXPECT_NE(r.failures[0].find("0.85"), std::string::npos) << r.failures[0];
  const auto upper = bench::check_regression(summary_with(0.99, 0.0), "sum.json",
                                             thresholds({{"max_success_rate", 0.98}}), "thr.json");
  EXPECT_EQ(upper.failures.size(), 1u);
}

TEST(Regression, ARowMissingFromTheSummaryIsAFailure) {
  auto t = thresholds({{"min_success_rate", 0.5}});
  t["rows"][0]["planner"] = "other";
  const auto r = bench::check_regression(summary_with(1.0, 0.0), "sum.json", t, "thr.json");
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_NE(r.failures[0].find("other"), std::string::npos);
}

TEST(Regression, OnlyPresentChecksTheRowsASubsetRunHas) {
  auto t = thresholds({{"min_success_rate", 0.9}});
  t["rows"].push_back(json{{"scenario", "s"}, {"planner", "absent"}, {"min_success_rate", 0.5}});
  const auto r = bench::check_regression(summary_with(0.95, 0.0), "sum.json", t, "thr.json", true);
  EXPECT_EQ(r.checked, 1);
  EXPECT_EQ(r.absent, 1);
  EXPECT_TRUE(r.failures.empty());
  // The present row still fails when it breaks its bound.
  EXPECT_EQ(bench::check_regression(summary_with(0.5, 0.0), "sum.json", t, "thr.json", true).failures.size(), 1u);
  // A summary that matches no row is no pass.
  auto none = thresholds({{"min_success_rate", 0.9}});
  none["rows"][0]["planner"] = "absent";
  EXPECT_THROW(bench::check_regression(summary_with(1.0, 0.0), "sum.json", none, "thr.json", true), InputError);
}

TEST(Regression, MalformedThresholdsAreInputErrors) {
  const auto s = summary_with(1.0, 0.0);
  EXPECT_THROW(bench::check_regression(s, "sum.json", json{{"rows", json::array()}}, "thr.json"), InputError);
  EXPECT_THROW(bench::check_regression(s, "sum.json", thresholds({{"min_sucess_rate", 0.5}}), "thr.json"), InputError);
  EXPECT_THROW(bench::check_regression(s, "sum.json", thresholds({{"min_success_rate", 1.5}}), "thr.json"), InputError);
  EXPECT_THROW(bench::check_regression(s, "sum.json", thresholds(json::object()), "thr.json"), InputError);
  EXPECT_THROW(bench::check_regression(s, "sum.json", json::array(), "thr.json"), InputError);
  EXPECT_THROW(bench::check_regression(json{{"rows", 3}}, "sum.json", thresholds({{"min_success_rate", 0.5}}),
                                       "thr.json"),
               InputError);
}

}  // namespace
}  // namespace porca::testing
