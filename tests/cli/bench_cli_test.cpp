// porca bench / sweep / plot / check-regression through the command line.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "core/text_format.h"

namespace porca::testing {
namespace {

const std::string kSmall =
    "bench --quiet --scenarios " + std::string(PORCA_SOURCE_DIR) +
    "/scenarios/oncoming_crowd.json --planners const-speed,reactive --trials 3 --seed 9";

/// The rows without timing, which differ between identical runs.
nlohmann::json deterministic(const std::string& summary_file) {
  auto s = nlohmann::json::parse(read_text(summary_file));
  for (auto& r : s["rows"]) {
    r.erase("planning_ms");
    r.erase("realtime_factor");
  }
  return s;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  for (const auto cell : split_csv_line(line)) out.emplace_back(cell);
  return out;
}

TEST(BenchCli, WritesTrialsSummaryAndManifest) {
  TempDir dir;
  const auto r = run_porca(kSmall + " --out " + dir.file("b"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(read_text(dir.file("b/summary.json")));
  ASSERT_EQ(s["rows"].size(), 2u);
  for (const auto& row : s["rows"]) {
    for (const char* k : {"scenario", "planner", "trials", "successes", "success_rate", "collision_rate",
                          "travel_time_s", "accel_decel"}) {
      EXPECT_TRUE(row.contains(k)) << k;
    }
    EXPECT_EQ(row["success_rate"]["ci95"].size(), 2u);
  }
  const std::string trials = read_text(dir.file("b/trials.jsonl"));
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 6);
  const auto m = nlohmann::json::parse(read_text(dir.file("b/manifest.json")));
  for (const char* k : {"config", "version", "compiler", "threads", "host", "wall_time_s_this_invocation"}) {
    EXPECT_TRUE(m.contains(k)) << k;
  }
  EXPECT_EQ(m["status"], "complete");
  // The CSV agrees with the JSON summary, column by column, for every row.
  std::istringstream csv(read_text(dir.file("b/summary.csv")));
  std::string header, line;
  std::getline(csv, header);
  const auto columns = split(header);
  int rows = 0;
  const auto summary = nlohmann::json::parse(read_text(dir.file("b/summary.json")));
  while (std::getline(csv, line)) {
    const auto cells = split(line);
    ASSERT_EQ(cells.size(), columns.size()) << line;
    const auto at = [&](const std::string& name) {
      return cells[static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin())];
    };
    EXPECT_EQ(at("scenario"), "oncoming_crowd");
    EXPECT_EQ(at("trials"), "3");
    bool found = false;
    for (const auto& row : summary["rows"]) {
      if (row["planner"] != at("planner")) continue;
      found = true;
      EXPECT_DOUBLE_EQ(std::stod(at("success_rate")), row["success_rate"]["value"].get<double>()) << line;
    }
    EXPECT_TRUE(found) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2);
}

TEST(BenchCli, OneAndTwoThreadsGiveTheSameSummary) {
  TempDir dir;
  ASSERT_EQ(run_porca(kSmall + " --threads 1 --out " + dir.file("a")).status, 0);
  ASSERT_EQ(run_porca(kSmall + " --threads 2 --out " + dir.file("b")).status, 0);
  EXPECT_EQ(deterministic(dir.file("a/summary.json")), deterministic(dir.file("b/summary.json")));
}

TEST(BenchCli, ResumeAfterAKillGivesTheSameSummary) {
  TempDir dir;
  ASSERT_EQ(run_porca(kSmall + " --out " + dir.file("full")).status, 0);
  ASSERT_EQ(run_porca(kSmall + " --out " + dir.file("cut")).status, 0);
  // Simulate a kill: keep two whole lines and half of the third; drop the summary.
  const std::string trials = read_text(dir.file("cut/trials.jsonl"));
  std::size_t pos = 0;
  for (int i = 0; i < 2; ++i) pos = trials.find('\n', pos) + 1;
  {
    std::ofstream out(dir.file("cut/trials.jsonl"), std::ios::trunc);
    out << trials.substr(0, pos + 40);
  }
  std::filesystem::remove(dir.file("cut/summary.json"));
  const auto r = run_porca(kSmall + " --resume --out " + dir.file("cut"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(deterministic(dir.file("full/summary.json")), deterministic(dir.file("cut/summary.json")));
  const std::string again = read_text(dir.file("cut/trials.jsonl"));
  EXPECT_EQ(std::count(again.begin(), again.end(), '\n'), 6);  // none lost, none repeated
}

TEST(BenchCli, TheBinaryKnowsItsVersionAndEveryManifestRecordsIt) {
  const auto v = run_porca("--version");
  ASSERT_EQ(v.status, 0) << v.err;
  ASSERT_EQ(v.out.rfind("porca ", 0), 0u) << v.out;
  std::string version = v.out.substr(6);
  while (!version.empty() && version.back() == '\n') version.pop_back();
  EXPECT_FALSE(version.empty());
  EXPECT_NE(version, "unknown");  // built from a git checkout
  TempDir dir;
  ASSERT_EQ(run_porca(kSmall + " --out " + dir.file("b")).status, 0);
  const auto manifest = nlohmann::json::parse(read_text(dir.file("b/manifest.json")));
  EXPECT_EQ(manifest.at("version"), version);
  EXPECT_TRUE(manifest.contains("source_version"));
}

TEST(BenchCli, ByDefaultThePapersFivePlannersRunAndAllAddsEveryOther) {
  TempDir dir;
  const std::string base = "bench --quiet --scenarios " + std::string(PORCA_SOURCE_DIR) +
                           "/scenarios/oncoming_crowd.json --trials 1 --set simulation.time_limit=1 --out ";
  ASSERT_EQ(run_porca(base + dir.file("d")).status, 0);
  const auto d = nlohmann::json::parse(read_text(dir.file("d/manifest.json")));
  EXPECT_EQ(d["config"]["planners"], nlohmann::json::parse(
      R"(["const-speed", "reactive", "dynamic-hybrid-astar", "pomdp-pref-vel", "pomdp-porca"])"));
  ASSERT_EQ(run_porca(base + dir.file("a") + " --planners all").status, 0);
  const auto all = nlohmann::json::parse(read_text(dir.file("a/manifest.json")))["config"]["planners"];
  EXPECT_EQ(all.size(), 6u);
  EXPECT_EQ(all.back(), "pomdp-adaptive");
}

TEST(BenchCli, ARunKilledBeforeItsManifestCanStartAgain) {
  // A kill between opening the store and writing the first manifest leaves the lock and an empty
  // trials.jsonl: --resume has no manifest to go by, so a fresh run must take the directory.
  TempDir dir;
  std::filesystem::create_directories(dir.file("cut"));
  dir.write("cut/.lock", "");
  dir.write("cut/trials.jsonl", "");
  const auto r = run_porca(kSmall + " --out " + dir.file("cut"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::filesystem::create_directories(dir.file("kept"));
  dir.write("kept/trials.jsonl", "{}\n");  // but a line of anything is something to keep
  EXPECT_EQ(run_porca(kSmall + " --out " + dir.file("kept")).status, 2);
}

TEST(BenchCli, BadInputIsOneLineExitTwoAndLeavesResultsUntouched) {
  TempDir dir;
  ASSERT_EQ(run_porca(kSmall + " --out " + dir.file("b")).status, 0);
  const std::string before = read_text(dir.file("b/summary.json"));
  const std::string scen = kScenarios + "oncoming_crowd.json";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"bench --scenarios nowhere --trials 1 --out " + dir.file("x"), "nowhere"},
      {"bench --scenarios " + scen + " --planners teleport --trials 1 --out " + dir.file("x"), "teleport"},
      {"bench --scenarios " + scen + " --planners reactive --trials 0 --out " + dir.file("x"), "--trials"},
      {kSmall + " --out " + dir.file("b"), "not empty"},
      {"bench --quiet --scenarios " + scen + " --planners reactive --trials 5 --resume --out " + dir.file("b"),
       "another configuration"},
      {"bench --scenarios " + scen + " --planners reactive --trials 1 --resume --out " + dir.file("none"),
       "nothing to resume"},
      {"bench --scenarios " + scen + " --planners reactive --trials 1 --param reactive.d_nearr=1 --out " + dir.file("x"),
       "reactive.d_nearr"},
  };
  for (const auto& [args, expect] : cases) {
    const auto r = run_porca(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(expect), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(read_text(dir.file("b/summary.json")), before);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x")));
}

TEST(SweepCli, RunsTheCartesianProduct) {
  TempDir dir;
  const auto r = run_porca("sweep --scenario " + std::string(PORCA_SOURCE_DIR) +
                           "/scenarios/oncoming_crowd.json --planner reactive --param d_near=1,2 "
                           "--param reactive.d_far=4,5,6 --trials 1 --out " + dir.file("s"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(read_text(dir.file("s/sweep.json")));
  ASSERT_EQ(s["rows"].size(), 6u);
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& row : s["rows"]) {
    seen.insert({row["params"]["reactive.d_near"].get<std::string>(), row["params"]["reactive.d_far"].get<std::string>()});
  }
  EXPECT_EQ(seen.size(), 6u);
  const std::string csv = read_text(dir.file("s/sweep.csv"));
  EXPECT_EQ(csv.rfind("reactive.d_near,reactive.d_far,scenario,planner", 0), 0u);
}

TEST(SweepCli, TwoAxesArePlottedAndAPlannerNoAxisTouchesRunsOncePerValueItSees) {
  TempDir dir;
  const auto r = run_porca("sweep --scenario " + std::string(PORCA_SOURCE_DIR) +
                           "/scenarios/oncoming_crowd.json --planners reactive,const-speed --param reactive.d_near=1,2 "
                           "--set crowd.generators.0.count=10,20 --trials 2 --out " + dir.file("s"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(read_text(dir.file("s/sweep.json")));
  ASSERT_EQ(s["rows"].size(), 8u);  // 2 x 2 combinations x 2 planners
  // Const-Speed depends on the crowd's count, not on Reactive's d_near: it ran in two
  // combinations (one per count), and its rows for the other d_near are those trials.
  std::map<std::string, std::set<std::string>> ran;  // count -> where const-speed ran
  for (const auto& row : s["rows"]) {
    if (row["planner"] == "const-speed") ran[row["set"]["crowd.generators.0.count"]].insert(row["run_in"].get<std::string>());
  }
  ASSERT_EQ(ran.size(), 2u);
  for (const auto& [count, where] : ran) EXPECT_EQ(where.size(), 1u) << count;
  int benches_with_const_speed = 0;
  for (int k = 0; k < 4; ++k) {
    const auto m = nlohmann::json::parse(read_text(dir.file("s/combo-" + std::to_string(k) + "/manifest.json")));
    const auto planners = m["config"]["planners"];
    benches_with_const_speed += std::count(planners.begin(), planners.end(), "const-speed");
  }
  EXPECT_EQ(benches_with_const_speed, 2);
  // Plots for two axes: a line per planner and count.
  const std::string svg = read_text(dir.file("s/plots/success_rate.svg"));
  EXPECT_NE(svg.find("reactive crowd.generators.0.count=20"), std::string::npos);
  // porca plot reads a sweep directory too, and needs --force to replace what is there.
  EXPECT_EQ(run_porca("plot " + dir.file("s")).status, 2);
  const auto again = run_porca("plot " + dir.file("s") + " --force");
  EXPECT_EQ(again.status, 0) << again.err;
}

TEST(PlotCli, AxisTicksAreRoundAndAnEmptyBarIsExplained) {
  TempDir dir;
  ASSERT_EQ(run_porca("bench --quiet --scenarios " + std::string(PORCA_SOURCE_DIR) +
                      "/scenarios/stationary_crowd.json --planners reactive --trials 2 --out " + dir.file("b")).status, 0);
  ASSERT_EQ(run_porca("plot " + dir.file("b")).status, 0);
  const std::string svg = read_text(dir.file("b/plots/travel_time_s.svg"));
  EXPECT_NE(svg.find(">n/a</text>"), std::string::npos) << svg;  // Reactive never arrives in the standing crowd
  EXPECT_NE(svg.find("n/a: no trial counted"), std::string::npos);
  // Tick labels are multiples of 1, 2, 2.5 or 5 times a power of ten.
  const std::string oncoming = dir.file("o");
  ASSERT_EQ(run_porca(kSmall + " --out " + oncoming).status, 0);
  ASSERT_EQ(run_porca("plot " + oncoming).status, 0);
  const std::string t = read_text(oncoming + "/plots/travel_time_s.svg");
  std::size_t pos = 0;
  int ticks = 0;
  while ((pos = t.find("text-anchor=\"end\">", pos)) != std::string::npos) {
    pos += 18;
    const std::string label = t.substr(pos, t.find('<', pos) - pos);
    if (label.empty() || !std::isdigit(static_cast<unsigned char>(label[0]))) continue;  // not a tick
    const double v = std::stod(label);
    if (ticks > 0) {
      const double step = v / ticks;
      const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
      EXPECT_TRUE(std::fabs(mantissa - 1) < 1e-9 || std::fabs(mantissa - 2) < 1e-9 || std::fabs(mantissa - 2.5) < 1e-9 ||
                  std::fabs(mantissa - 5) < 1e-9)
          << label;
    }
    ++ticks;
  }
  EXPECT_EQ(ticks, 5);
}

TEST(PlotCli, DrawsOneSvgPerMetric) {
  TempDir dir;
  ASSERT_EQ(run_porca(kSmall + " --out " + dir.file("b")).status, 0);
  const auto r = run_porca("plot " + dir.file("b"));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* m : {"success_rate", "collision_rate", "travel_time_s", "accel_decel"}) {
    EXPECT_NE(read_text(dir.file(std::string("b/plots/") + m + ".svg")).find("<svg"), std::string::npos) << m;
  }
}

TEST(CheckRegressionCli, NamesTheFailingRow) {
  TempDir dir;
  ASSERT_EQ(run_porca(kSmall + " --out " + dir.file("b")).status, 0);
  const auto ok = dir.write("ok.json", R"({"rows": [{"scenario": "oncoming_crowd", "planner": "reactive",
    "min_success_rate": 0.0, "max_collision_rate": 1.0}]})");
  EXPECT_EQ(run_porca("check-regression " + dir.file("b/summary.json") + " " + ok).status, 0);
  // A regression is exit 3, naming the row; a bound outside [0, 1] is bad input, exit 2.
  const auto regressed = dir.write("regressed.json", R"({"rows": [{"scenario": "oncoming_crowd",
    "planner": "const-speed", "max_success_rate": 0.5}]})");
  const auto r = run_porca("check-regression " + dir.file("b/summary.json") + " " + regressed);
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("oncoming_crowd/const-speed"), std::string::npos) << r.err;
  const auto bad = dir.write("bad.json", R"({"rows": [{"scenario": "oncoming_crowd", "planner": "const-speed",
    "min_success_rate": 1.01}]})");
  const auto b = run_porca("check-regression " + dir.file("b/summary.json") + " " + bad);
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.err.find("/rows/0/min_success_rate"), std::string::npos) << b.err;
  for (const char* text : {R"({"rows": []})", R"({"rows": [{"scenario": "oncoming_crowd", "planner": "reactive",
    "min_sucess_rate": 0.5}]})", R"({"rows": [{"scenario": 3, "planner": "reactive", "min_success_rate": 0.5}]})"}) {
    const auto f = dir.write("odd.json", text);
    const auto o = run_porca("check-regression " + dir.file("b/summary.json") + " " + f);
    EXPECT_EQ(o.status, 2) << text << o.err;
  }
}

}  // namespace
}  // namespace porca::testing

namespace porca::testing {
namespace {

TEST(PredictCli, WritesJsonAndCsvAndRejectsBadData) {
  TempDir dir;
  std::string track;
  for (int i = 0; i < 20; ++i) track += std::to_string(10 * i) + "\t1\t" + std::to_string(0.5 * i) + "\t0\n";
  std::filesystem::create_directories(dir.file("d"));
  std::filesystem::create_directories(dir.file("bad"));
  dir.write("d/a.txt", track);
  const auto r = run_porca("predict --data " + dir.file("d") + " --out " + dir.file("o/t1.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(read_text(dir.file("o/t1.json")));
  ASSERT_EQ(j["datasets"].size(), 1u);
  for (const char* m : {"const-vel", "pref-vel", "orca", "porca"}) {
    for (const char* k : {"success_rate", "success_ci95", "ade", "fde"}) {
      EXPECT_TRUE(j["datasets"][0]["models"][m].contains(k)) << m << k;
    }
  }
  EXPECT_NE(read_text(dir.file("o/t1.csv")).find("d,all,porca,5,"), std::string::npos);
  dir.write("bad/a.txt", "0\t1\t0\t0\n10\t1\t1\n");
  for (const auto& [args, expect] : std::vector<std::pair<std::string, std::string>>{
           {"predict --data " + dir.file("bad") + " --out " + dir.file("x.json"), "a.txt:2"},
           {"predict --data " + dir.file("nothing") + " --out " + dir.file("x.json"), "nothing"},
           {"predict --data " + dir.file("d") + " --format hdf5 --out " + dir.file("x.json"), "hdf5"},
           {"predict --data " + dir.file("d") + " --models orca,sfm --out " + dir.file("x.json"), "sfm"}}) {
    const auto b = run_porca(args);
    EXPECT_EQ(b.status, 2) << args;
    EXPECT_NE(b.err.find(expect), std::string::npos) << b.err;
    EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.json")));
}

}  // namespace
}  // namespace porca::testing
