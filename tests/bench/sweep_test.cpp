// porca sweep: one row per combination and planner, the axis values beside Table II's columns,
// resumable, and bad axes rejected before anything is written.
#include "bench/sweep.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace porca::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct SweepOut {
  fs::path dir = fs::temp_directory_path() /
                 ("porca_sweep_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  SweepOut() { fs::remove_all(dir); }
  ~SweepOut() { fs::remove_all(dir); }
};

bench::SweepConfig small(const fs::path& out) {
  bench::SweepConfig c;
  c.scenario = "oncoming_crowd";
  c.planners = {"const-speed", "reactive"};
  c.set_axes = {"crowd.generators.0.count=2,4"};
  c.param_axes = {"reactive.d_far=4,6"};
  c.trials = 2;
  c.threads = 1;
  c.out = out.string();
  c.progress = false;
  return c;
}

TEST(Sweep, OneRowPerCombinationAndPlannerWithItsAxisValues) {
  SweepOut out;
  const auto sweep = bench::run_sweep(small(out.dir));
  ASSERT_EQ(sweep.at("rows").size(), 2u * 2u * 2u);
  std::set<std::pair<std::string, std::string>> combos;
  for (const auto& r : sweep["rows"]) {
    EXPECT_EQ(r.at("trials").get<int>(), 2);
    const auto& axes = r.at("axes");
    combos.insert({axes.at("crowd.generators.0.count").get<std::string>(),
                   axes.at("reactive.d_far").get<std::string>()});
    EXPECT_TRUE(r.contains("success_rate"));
  }
  EXPECT_EQ(combos.size(), 4u);
  const std::string csv = bench::sweep_csv(sweep);
  // Parameter axes first, then scenario fields, then Table II's columns.
  EXPECT_EQ(csv.rfind("reactive.d_far,crowd.generators.0.count,scenario,planner", 0), 0u) << csv.substr(0, 120);
  // The scenario field was applied: trials of count 4 met two pedestrians more than of count 2.
  std::map<std::string, std::set<int>> pedestrians;
  for (const auto& combo : fs::directory_iterator(out.dir)) {
    if (combo.path().filename().string().rfind("combo-", 0) != 0) continue;
    std::ifstream manifest(combo.path() / "manifest.json");
    const auto count = json::parse(manifest)["config"]["extra"]["sweep"]["crowd.generators.0.count"].get<std::string>();
    std::ifstream trials(combo.path() / "trials.jsonl");
    for (std::string line; std::getline(trials, line);) pedestrians[count].insert(json::parse(line)["pedestrians"].get<int>());
  }
  ASSERT_EQ(pedestrians["2"].size(), 1u);
  ASSERT_EQ(pedestrians["4"].size(), 1u);
  EXPECT_EQ(*pedestrians["4"].begin() - *pedestrians["2"].begin(), 2);
  EXPECT_TRUE(fs::exists(out.dir / "sweep.json"));
  EXPECT_TRUE(fs::exists(out.dir / "sweep.csv"));
}

TEST(Sweep, ResumingAFinishedSweepGivesTheSameRows) {
  SweepOut out;
  auto c = small(out.dir);
  const auto first = bench::run_sweep(c);
  c.resume = true;
  const auto again = bench::run_sweep(c);
  ASSERT_EQ(first["rows"].size(), again["rows"].size());
  for (std::size_t i = 0; i < first["rows"].size(); ++i) {
    EXPECT_EQ(first["rows"][i]["success_rate"], again["rows"][i]["success_rate"]);
    EXPECT_EQ(first["rows"][i]["axes"], again["rows"][i]["axes"]);
  }
}

TEST(Sweep, BadAxesAreRejectedBeforeAnythingIsWritten) {
  SweepOut out;
  for (const auto& change : std::vector<std::function<void(bench::SweepConfig&)>>{
           [](auto& c) { c.set_axes = {"crowd.generators.0.count=2,-4"}; },
           [](auto& c) { c.set_axes = {"crowd.no_such_field=1,2"}; },
           [](auto& c) { c.param_axes = {"reactive.no_such=1,2"}; },
           [](auto& c) { c.param_axes = {"reactive.d_far=4,4"}; },
           [](auto& c) { c.param_axes = {"reactive.d_far=4", "reactive.d_far=5"}; },
           [](auto& c) { c.set_axes = {"crowd.generators.0.count="}; },
       }) {
    auto c = small(out.dir);
    change(c);
    EXPECT_THROW(bench::run_sweep(c), InputError);
    EXPECT_FALSE(fs::exists(out.dir / "combo-0" / "trials.jsonl"));
    EXPECT_FALSE(fs::exists(out.dir / "sweep.json"));
  }
}

}  // namespace
}  // namespace porca::testing
