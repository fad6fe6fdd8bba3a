// The contributor's proof: the toy planner, crowd model and metric of tests/extensions/, each one
// file and one list entry, run through the real CLI (porca_toys: porca plus list.cpp) end to end.
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace porca::testing {
namespace {

using nlohmann::json;

std::vector<json> lines(const std::string& path) {
  std::vector<json> out;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
  return out;
}

TEST(Extensions, ListNamesTheToysWithTheirParameters) {
  const auto r = run_porca("list");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("planner   toy-stop-and-go"), std::string::npos);
  EXPECT_NE(r.out.find("--param toy-stop-and-go.gap  m, (0, 50]; default 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("model     toy-dawdle"), std::string::npos);
  EXPECT_NE(r.out.find("crowd.params.dawdle_share"), std::string::npos);
  // The plain binary has none of them: the entries are the test build's.
  const std::string plain = std::string(PORCA_PLAIN_BIN) + " list 2>&1 | grep -q toy-";
  EXPECT_NE(std::system(plain.c_str()), 0);
}

TEST(Extensions, BenchRunsTheToyPlannerInTheToyCrowdAndSummarisesTheToyMetric) {
  TempDir dir;
  const std::string out = dir.file("b");
  const auto r = run_porca("bench --scenarios " + kScenarios + "stationary_crowd.json --planners toy-stop-and-go,reactive" +
                           " --trials 3 --set crowd.model=toy-dawdle --set crowd.params.dawdle_share=0.3" +
                           " --param toy-stop-and-go.gap=2 --threads 2 --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto trials = lines(out + "/trials.jsonl");
  ASSERT_EQ(trials.size(), 6u);
  for (const auto& t : trials) {
    ASSERT_TRUE(t.contains("toy_top_speed")) << t.dump();
    // Reactive waits for the people standing in its way (the paper's 0 success), and a vehicle
    // told to stand stands (vehicle.control_noise_model): its top speed may be 0.
    if (t["planner"] == "toy-stop-and-go") {
      EXPECT_GT(t["toy_top_speed"].get<double>(), 0.0);
    }
    EXPECT_GE(t["toy_top_speed"].get<double>(), 0.0);
    EXPECT_LE(t["toy_top_speed"].get<double>(), 1.0 + 1e-9);  // the scooter's max speed
    if (t["planner"] == "toy-stop-and-go") {
      ASSERT_TRUE(t.contains("planner_stats")) << t.dump();
      EXPECT_TRUE(t["planner_stats"].contains("nearest_m"));
    }
  }
  const json summary = json::parse(read_text(out + "/summary.json"));
  ASSERT_EQ(summary["rows"].size(), 2u);
  for (const auto& row : summary["rows"]) {
    EXPECT_EQ(row["toy_top_speed"]["n"], 3) << row.dump();
    EXPECT_TRUE(row["toy_top_speed"]["ci95"].is_array());
  }
  EXPECT_NE(read_text(out + "/summary.csv").find(",toy_top_speed,toy_top_speed_lo,toy_top_speed_hi"), std::string::npos);
  const json manifest = json::parse(read_text(out + "/manifest.json"));
  EXPECT_EQ(manifest["status"], "complete");

  // The same trials again from one thread, and after a resume: the toy is as deterministic as the rest.
  const std::string again = dir.file("c");
  ASSERT_EQ(run_porca("bench --scenarios " + kScenarios + "stationary_crowd.json --planners toy-stop-and-go,reactive" +
                      " --trials 3 --set crowd.model=toy-dawdle --set crowd.params.dawdle_share=0.3" +
                      " --param toy-stop-and-go.gap=2 --threads 1 --out " + again)
                .status,
            0);
  const auto strip = [](json t) {
    for (const char* k : {"planning_ms", "wall_time_s", "realtime_factor", "planner_stats"}) t.erase(k);
    return t;
  };
  const auto second = lines(again + "/trials.jsonl");
  ASSERT_EQ(second.size(), trials.size());
  for (const auto& t : trials) {
    bool found = false;
    for (const auto& u : second) {
      if (u["planner"] == t["planner"] && u["trial"] == t["trial"]) found = strip(u) == strip(t);
      if (found) break;
    }
    EXPECT_TRUE(found) << t.dump();
  }

  const auto plot = run_porca("plot " + out);
  ASSERT_EQ(plot.status, 0) << plot.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/plots/toy_top_speed.svg"));
  EXPECT_TRUE(std::filesystem::exists(out + "/plots/success_rate.svg"));
}

TEST(Extensions, TheToysParametersAreCheckedByTheirTables) {
  TempDir dir;
  auto r = run_porca("run --scenario " + kScenarios + "stationary_crowd.json --planner toy-stop-and-go --seed 3" +
                     " --param toy-stop-and-go.gap=0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--param toy-stop-and-go.gap=0: expected a number in (0, 50]"), std::string::npos) << r.err;
  r = run_porca("run --scenario " + kScenarios + "stationary_crowd.json --planner reactive --seed 3" +
                " --set crowd.model=toy-dawdle --set crowd.params.dawdle_share=2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("dawdle_share"), std::string::npos) << r.err;
  r = run_porca("run --scenario " + kScenarios + "stationary_crowd.json --planner toy-stop-and-go --seed 3 --trace " +
                dir.file("t.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json line = json::parse(r.out);
  EXPECT_TRUE(line.contains("toy_top_speed"));
  const json trace = json::parse(read_text(dir.file("t.json")));
  EXPECT_EQ(trace["result"]["toy_top_speed"], line["toy_top_speed"]);
}

}  // namespace
}  // namespace porca::testing
