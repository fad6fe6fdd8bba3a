// porca planner-bench: decision times on recorded situations, in the world the run names.
#include <gtest/gtest.h>

#include "bench/planner_bench.h"
#include "core/input_error.h"

namespace porca::testing {
namespace {

bench::PlannerBenchConfig short_bench() {
  bench::PlannerBenchConfig c;
  c.scenario = "scenarios/oncoming_crowd.json";  // tests run in the source tree
  c.planner = "reactive";
  c.seeds = {1};
  c.decisions = 6;
  return c;
}

TEST(PlannerBench, TimesTheDecisionsOfTheWorldItsSettingsMake) {
  auto c = short_bench();
  const auto home = bench::bench_planner(c);
  EXPECT_EQ(home.at("decisions"), 6);
  EXPECT_TRUE(home.at("set").empty());
  EXPECT_EQ(home.at("crowd_model"), "porca");
  c.set = {"crowd.model=social-force"};
  const auto other = bench::bench_planner(c);
  EXPECT_EQ(other.at("set"), nlohmann::json::array({"crowd.model=social-force"}));
  EXPECT_EQ(other.at("crowd_model"), "social-force");
  EXPECT_EQ(other.at("decisions"), 6);
  EXPECT_GT(other.at("ms").at("median").get<double>(), 0.0);
}

TEST(PlannerBench, ABadSettingIsAnInputError) {
  auto c = short_bench();
  c.set = {"crowd.model=walking"};
  EXPECT_THROW(bench::bench_planner(c), InputError);
  c.set = {"no_equals_sign"};
  EXPECT_THROW(bench::bench_planner(c), InputError);
}

}  // namespace
}  // namespace porca::testing
