// What a hostile user tries, family by family: every case must end in one clear line on stderr
// and exit 2 (bad input) or 3 (a regression found), never a crash, a hang, exit 1, a silent
// default or a clobbered result.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace porca::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json shipped(const std::string& name) { return json::parse(read_text(kScenarios + name + ".json")); }

/// Bad input: exit 2, one line naming `needle`.
void expect_bad(const CommandResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
}

TEST(HostileInput, DeeplyNestedJsonIsRejectedNotACrash) {
  TempDir dir;
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  expect_bad(run_porca("validate " + dir.write("deep.json", deep)), "nested deeper than 64");
  const std::string agents = dir.write("a.csv", "id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed\n1,0,0,0,0,0.3,1.5,5,0,1.2\n");
  expect_bad(run_porca("crowd --agents " + agents + " --obstacles " + dir.write("o.json", "{\"obstacles\": " + deep + "}") +
                       " --out " + dir.file("t.csv")),
             "nested deeper than 64");
  EXPECT_FALSE(fs::exists(dir.file("t.csv")));
}

TEST(HostileInput, NumbersBeyondDoubleRangeAreBadInput) {
  TempDir dir;
  std::string text = shipped("stationary_crowd").dump();
  text.replace(text.find("\"max_speed\":1.0"), 15, "\"max_speed\":1e400");
  expect_bad(run_porca("validate " + dir.write("s.json", text)), "number overflow");
}

TEST(HostileInput, ValuesThatWouldCrashBox2DOrNeverEndAreRejected) {
  TempDir dir;
  auto huge = shipped("oncoming_crowd");
  huge["world"]["bounds"] = json::parse("[[-1e308, -8], [1e308, 8]]");
  expect_bad(run_porca("validate " + dir.write("a.json", huge.dump())), "/world/bounds/0");
  auto fast = shipped("oncoming_crowd");
  fast["crowd"]["pedestrians"] = json::parse(R"([{"position": [10, 5], "velocity": [1e308, 0], "intention": "stop"}])");
  expect_bad(run_porca("validate " + dir.write("b.json", fast.dump())), "/crowd/pedestrians/0/velocity");
  auto endless = shipped("oncoming_crowd");
  endless["simulation"]["planner_period"] = 1e-300;
  expect_bad(run_porca("validate " + dir.write("c.json", endless.dump())), "/simulation/planner_period");
  auto long_run = shipped("oncoming_crowd");
  long_run["simulation"]["time_limit"] = 1e6;
  long_run["simulation"]["planner_period"] = 0.01;
  expect_bad(run_porca("validate " + dir.write("d.json", long_run.dump())), "/simulation/time_limit");
}

TEST(HostileInput, RoutesThroughWallsAndWalledInGoalsDoNotValidate) {
  TempDir dir;
  auto wall = shipped("oncoming_crowd");
  wall["world"]["obstacles"] = json::parse("[[[7, -1], [8, -1], [8, 1], [7, 1]]]");
  expect_bad(run_porca("validate " + dir.write("wall.json", wall.dump())), "/path/waypoints/0");
  auto short_route = shipped("oncoming_crowd");
  short_route["path"]["waypoints"] = json::parse("[[0, 0], [8, 0]]");
  expect_bad(run_porca("validate " + dir.write("short.json", short_route.dump())), "/path/waypoints");
  auto walled = shipped("plaza_150");
  walled["world"]["obstacles"].push_back(json::parse("[[34, 23], [38, 23], [38, 23.5], [34, 23.5]]"));
  walled["world"]["obstacles"].push_back(json::parse("[[34, 26.5], [38, 26.5], [38, 27], [34, 27]]"));
  walled["world"]["obstacles"].push_back(json::parse("[[34, 23.5], [34.5, 23.5], [34.5, 26.5], [34, 26.5]]"));
  walled["world"]["obstacles"].push_back(json::parse("[[37.5, 23.5], [38, 23.5], [38, 26.5], [37.5, 26.5]]"));
  expect_bad(run_porca("validate " + dir.write("walled.json", walled.dump())), "/vehicle/goal");
}

TEST(HostileInput, ThreadsTrialsAndStepsBeyondTheirRanges) {
  TempDir dir;
  expect_bad(run_porca("bench --scenarios oncoming_crowd --planners reactive --trials 1 --threads 50000 --out " + dir.file("b")),
             "--threads");
  expect_bad(run_porca("bench --scenarios oncoming_crowd --planners reactive --trials 9223372036854775807 --out " + dir.file("b")),
             "--trials");
  EXPECT_FALSE(fs::exists(dir.file("b")));
  const std::string agents = dir.write("a.csv", "id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed\n1,0,0,0,0,0.3,1.5,5,0,1.2\n");
  expect_bad(run_porca("crowd --agents " + agents + " --steps 2147483647 --out " + dir.file("t.csv")), "--steps");
  expect_bad(run_porca("crowd-bench --model orca --n 10 --threads 40000"), "--threads");
}

TEST(HostileInput, NanAndNegativeNumbersInFlags) {
  TempDir dir;
  const std::string agents = dir.write("a.csv", "id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed\n1,0,0,0,0,0.3,1.5,5,0,1.2\n");
  expect_bad(run_porca("crowd --agents " + agents + " --dt nan --out " + dir.file("t.csv")), "--dt");
  EXPECT_FALSE(fs::exists(dir.file("t.csv")));
  expect_bad(run_porca("run --scenario oncoming_crowd --planner const-speed --speed nan"), "--speed");
  expect_bad(run_porca("predict --data " + agents + " --threshold nan"), "--threshold");
  expect_bad(run_porca("run --scenario oncoming_crowd --planner const-speed --seed -1"), "--seed");
}

TEST(HostileInput, WhatWasSilentlyAcceptedIsAnError) {
  TempDir dir;
  expect_bad(run_porca("bench --scenarios oncoming_crowd --planners , --trials 1 --out " + dir.file("b")), "--planners");
  expect_bad(run_porca("bench --scenarios oncoming_crowd --planners reactive --trials 1 --param pomdp-porca.trials=5 --out " +
                       dir.file("b")),
             "not in this run");
  expect_bad(run_porca("run --scenario oncoming_crowd --planner reactive --param pomdp-porca.trials=5"), "another planner");
  expect_bad(run_porca("sweep --scenario oncoming_crowd --planner reactive --param d_near=1,2 --param reactive.d_near=3 --out " +
                       dir.file("s")),
             "swept twice");
  EXPECT_FALSE(fs::exists(dir.file("b")));
  EXPECT_FALSE(fs::exists(dir.file("s")));
}

TEST(HostileInput, MalformedResultFilesForPlotAndCheckRegression) {
  TempDir dir;
  fs::create_directories(dir.file("r"));
  for (const char* summary : {R"({"rows": 3})", R"({"rows": [{}]})", R"({"rows": [{"scenario": "a", "planner": "b",
      "success_rate": {"value": "x"}}]})", R"([1, 2])"}) {
    dir.write("r/summary.json", summary);
    expect_bad(run_porca("plot " + dir.file("r")), "summary.json");
    expect_bad(run_porca("check-regression " + dir.file("r/summary.json") + " " + dir.file("r/summary.json")), "json");
  }
}

TEST(HostileInput, MalformedTracesForRender) {
  TempDir dir;
  const std::string base = "run --scenario oncoming_crowd --planner const-speed --seed 1 --trace ";
  ASSERT_EQ(run_porca(base + dir.file("t.json")).status, 0);
  auto trace = json::parse(read_text(dir.file("t.json")));
  trace["map"]["bounds"] = json::parse("[[], []]");
  expect_bad(run_porca("render " + dir.write("bad1.json", trace.dump()) + " -o " + dir.file("a.svg")), "malformed trace");
  trace = json::parse(read_text(dir.file("t.json")));
  trace["steps"][3]["pedestrians"][0] = json::array();
  expect_bad(run_porca("render " + dir.write("bad2.json", trace.dump()) + " -o " + dir.file("b.svg")), "malformed trace");
  EXPECT_FALSE(fs::exists(dir.file("a.svg")));
}

TEST(HostileInput, MalformedTracesForReplay) {
  TempDir dir;
  const std::string base = "run --scenario oncoming_crowd --planner pomdp-porca --param pomdp-porca.scenarios=5 "
                           "--param pomdp-porca.trials=5 --seed 1 --trace ";
  ASSERT_EQ(run_porca(base + dir.file("t.json")).status, 0);
  const auto good = json::parse(read_text(dir.file("t.json")));
  ASSERT_EQ(run_porca("replay " + dir.file("t.json") + " -o " + dir.file("ok.html")).status, 0);
  struct Case {
    const char* pointer;
    json value;
    const char* needle;
  };
  const std::vector<Case> cases = {
      {"/steps/3/pedestrians/0", json::array(), "steps[3].pedestrians[]: expected at least 6 entries"},
      {"/steps/3/vehicle/x", 1e300, "steps[3].vehicle.x: value 1e+300 outside [-1e7, 1e7]"},
      {"/dt", 0, "dt: must be > 0"},
      {"/steps/2/t", -5.0, "steps[2].t: time goes backwards"},
      {"/steps/1/decision/bounds/0/0", 7, "decision.bounds[].action: value 7 outside [0, 2]"},
      {"/steps/1/decision/beliefs/0/1/0", 1.5, "decision.beliefs[].p: value outside [0, 1]"},
      {"/steps/4/vehicle/action", "FLY", "expected ACCELERATE, MAINTAIN or DECELERATE"},
      {"/steps", json::array(), "steps: expected at least 1 entries"},
      {"/map/bounds", json::parse("[[], []]"), "map.bounds[0]: expected at least 2 entries"},
      {"/format", "porca-trace/0", "not a porca trace"},
  };
  int k = 0;
  for (const auto& c : cases) {
    auto bad = good;
    bad[json::json_pointer(c.pointer)] = c.value;
    const std::string file = dir.write("bad" + std::to_string(k) + ".json", bad.dump());
    const std::string out = dir.file("bad" + std::to_string(k++) + ".html");
    expect_bad(run_porca("replay " + file + " -o " + out), c.needle);
    EXPECT_FALSE(fs::exists(out)) << c.pointer;
  }
  expect_bad(run_porca("replay " + dir.file("t.json") + " -o " + dir.file("ok.html")), "--force");
  expect_bad(run_porca("replay " + dir.file("t.json") + " " + dir.file("t.json") + " " + dir.file("t.json") + " -o " +
                       dir.file("three.html")),
             "At Most 2");
}

TEST(HostileInput, ResultsAreNeverClobbered) {
  TempDir dir;
  const std::string run = "run --scenario oncoming_crowd --planner const-speed --seed 1 --trace " + dir.file("t.json");
  ASSERT_EQ(run_porca(run).status, 0);
  const std::string before = read_text(dir.file("t.json"));
  expect_bad(run_porca(run), "--force");
  EXPECT_EQ(read_text(dir.file("t.json")), before);
  EXPECT_EQ(run_porca(run + " --force").status, 0);
  // An output whose parent is a file.
  dir.write("file", "x");
  expect_bad(run_porca("run --scenario oncoming_crowd --planner const-speed --trace " + dir.file("file") + "/t.json"),
             "is a file");
  // predict: the JSON's CSV may not be the JSON itself; no --out writes nothing.
  expect_bad(run_porca("predict --data " + dir.file("t.json") + " --out " + dir.file("x.csv")), ".json");
}

TEST(HostileInput, TwoRunsCannotShareABenchDirectory) {
  TempDir dir;
  fs::create_directories(dir.file("b"));
  const int fd = ::open(dir.file("b/.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // as another porca process would
  expect_bad(run_porca("bench --scenarios oncoming_crowd --planners reactive --trials 2 --out " + dir.file("b")),
             "another porca process");
  ::close(fd);
  EXPECT_EQ(run_porca("bench --quiet --scenarios oncoming_crowd --planners reactive --trials 2 --out " + dir.file("b")).status, 0);
}

TEST(HostileInput, ClipsThatCannotBeImported) {
  TempDir dir;
  std::string peds = "id,frame,label,x_est,y_est,vx_est,vy_est\n";
  for (int f = 0; f < 60; ++f) peds += "1," + std::to_string(f) + ",ped,5," + std::to_string(0.05 * f) + ",0,1.5\n";
  const std::string ped = dir.write("c_traj_ped_filtered.csv", peds);
  const std::string out = dir.file("s.json");
  expect_bad(run_porca("import --data " + ped + " --format vci --crowd replay --out " + out), "has no recorded vehicle");
  std::string parked = "id,frame,label,x_est,y_est,psi_est,vel_est\n";
  for (int f = 0; f < 60; ++f) parked += "1," + std::to_string(f) + ",veh,0,0,0,0\n";
  dir.write("c_traj_veh_filtered.csv", parked);
  expect_bad(run_porca("import --data " + ped + " --format vci --crowd replay --out " + out), "vehicle 1 never moves");
  std::string moving = "id,frame,label,x_est,y_est,psi_est,vel_est\n";
  for (int f = 0; f < 60; ++f) moving += "1," + std::to_string(f) + ",veh," + std::to_string(0.05 * f) + ",-3,0,1.5\n";
  dir.write("c_traj_veh_filtered.csv", moving);
  expect_bad(run_porca("import --data " + ped + " --format vci --crowd replay --duration 0.3 --out " + out),
             "shorter than one planner period");
  expect_bad(run_porca("import --data " + ped + " --format vci --crowd parade --out " + out), "--crowd parade");
  dir.write("c_traj_ped_filtered.csv", peds + "2,3,ped,nan,1,0,0\n");
  expect_bad(run_porca("import --data " + ped + " --format vci --crowd replay --out " + out), "c_traj_ped_filtered.csv:62");
  EXPECT_FALSE(fs::exists(out));
  // A good clip imports, validates and refuses to be overwritten.
  dir.write("c_traj_ped_filtered.csv", peds);
  const auto ok = run_porca("import --data " + ped + " --format vci --crowd reactive --model social-force --out " + out);
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(run_porca("validate " + out).status, 0);
  expect_bad(run_porca("import --data " + ped + " --format vci --crowd replay --out " + out), "exists");
}

TEST(HostileInput, AClipWithAPersonKilometresAwayRunsOrIsRefusedWithExitTwo) {
  // One person 9.5 km from the rest stretches the imported world to 9 x 3 km: every planner either
  // runs it or refuses it up front (the map grid of Dynamic-Hybrid-A*), never exit 1.
  TempDir dir;
  std::string peds = "id,frame,label,x_est,y_est,vx_est,vy_est\n";
  for (int f = 0; f < 90; ++f) {
    peds += "1," + std::to_string(f) + ",ped,5," + std::to_string(0.05 * f) + ",0,1.5\n";
    peds += "2," + std::to_string(f) + ",ped,9000," + std::to_string(3000 + 0.02 * f) + ",0,0.6\n";
  }
  const std::string ped = dir.write("far_traj_ped_filtered.csv", peds);
  std::string moving = "id,frame,label,x_est,y_est,psi_est,vel_est\n";
  for (int f = 0; f < 90; ++f) moving += "1," + std::to_string(f) + ",veh," + std::to_string(0.05 * f) + ",-3,0,1.5\n";
  dir.write("far_traj_veh_filtered.csv", moving);
  for (const std::string crowd : {"replay", "reactive"}) {
    const std::string out = dir.file("far_" + crowd + ".json");
    const auto imported = run_porca("import --data " + ped + " --format vci --crowd " + crowd + " --out " + out);
    ASSERT_EQ(imported.status, 0) << imported.err;
    ASSERT_EQ(run_porca("validate " + out).status, 0);
    for (const std::string planner : {"const-speed", "reactive", "pomdp-porca", "pomdp-pref-vel"}) {
      const auto r = run_porca("run --scenario " + out + " --planner " + planner + " --seed 1");
      EXPECT_EQ(r.status, 0) << crowd << " " << planner << ": " << r.err;
    }
    expect_bad(run_porca("run --scenario " + out + " --planner dynamic-hybrid-astar --seed 1"), "distance grid");
  }
}

TEST(HostileInput, CsvFieldsWithCommasAreQuoted) {
  TempDir dir;
  auto s = shipped("oncoming_crowd");
  s["name"] = "odd, \"name\"";
  const std::string file = dir.write("odd.json", s.dump());
  ASSERT_EQ(run_porca("bench --quiet --scenarios " + file + " --planners reactive --trials 1 --out " + dir.file("b")).status, 0);
  const std::string csv = read_text(dir.file("b/summary.csv"));
  EXPECT_NE(csv.find("\"odd, \"\"name\"\"\",reactive,1,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace porca::testing
