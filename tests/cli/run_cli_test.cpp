// porca run / validate / list / render through the command line.
#include <algorithm>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "sim/model_spec.h"
#include "planners/registry.h"

namespace porca::testing {
namespace {

TEST(RunCli, PrintsTheTrialFieldsAsOneJsonLine) {
  const auto r = run_porca("run --scenario " + kScenarios + "oncoming_crowd.json --planner const-speed --seed 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"scenario", "planner", "seed", "reached_goal", "travel_time_s", "collisions",
                          "collided", "accelerations", "decelerations", "min_clearance_m", "decisions",
                          "planning_ms", "sim_time_s", "wall_time_s", "realtime_factor"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"mean", "p95", "max"}) EXPECT_TRUE(j["planning_ms"].contains(key)) << key;
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["scenario"], "oncoming_crowd");
}

TEST(RunCli, SpeedFlagSetsConstSpeed) {
  // Without control noise the speed is exactly the flag's (with it, every period adds its own).
  TempDir dir;
  auto scenario = nlohmann::json::parse(read_text(kScenarios + "oncoming_crowd.json"));
  scenario["vehicle"]["control_noise"] = 0.0;
  const std::string file = dir.write("quiet.json", scenario.dump());
  const auto r = run_porca("run --scenario " + file + " --planner const-speed --speed 0.9");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["mean_speed"].get<double>(), 0.9, 1e-9);
}

TEST(RunCli, TraceRendersToSvgAndIsReproducible) {
  TempDir dir;
  const std::string base = "run --scenario " + kScenarios + "stationary_crowd.json --planner const-speed --seed 4 --trace ";
  ASSERT_EQ(run_porca(base + dir.file("a.json")).status, 0);
  ASSERT_EQ(run_porca(base + dir.file("b.json")).status, 0);
  EXPECT_EQ(read_text(dir.file("a.json")), read_text(dir.file("b.json")));
  const auto t = nlohmann::json::parse(read_text(dir.file("a.json")));
  ASSERT_GT(t["steps"].size(), 10u);
  const auto& p = t["steps"][0]["pedestrians"][0];
  EXPECT_EQ(p.size(), 7u);  // id, x, y, vx, vy, hidden intention, hidden patience
  const auto r = run_porca("render " + dir.file("a.json") + " -o " + dir.file("a.svg"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = read_text(dir.file("a.svg"));
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("polyline"), std::string::npos);
}

TEST(RunCli, ValidateAcceptsTheShippedScenarios) {
  const auto r = run_porca("validate " + kScenarios + "stationary_crowd.json " + kScenarios +
                           "oncoming_crowd.json " + kScenarios + "plaza_150.json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "ok " + kScenarios + "stationary_crowd.json (20 pedestrians, 4 goals, 0 obstacles)\n" +
                       "ok " + kScenarios + "oncoming_crowd.json (30 pedestrians, 3 goals, 0 obstacles)\n" +
                       "ok " + kScenarios + "plaza_150.json (150 pedestrians, 7 goals, 4 obstacles)\n");
}

TEST(RunCli, ValidateShowsEveryBadFieldOfAFileAndRunTheFirst) {
  auto scenario = nlohmann::json::parse(read_text(kScenarios + "oncoming_crowd.json"));
  scenario["vehicle"]["max_speed"] = -1;
  scenario["simulation"]["substeps"] = 0;
  auto& g = scenario["crowd"]["generators"][0];
  g["cout"] = g["count"];
  g.erase("count");
  scenario["crowd"]["params"] = {{"time_horizon", -3}};
  TempDir dir;
  const std::string file = dir.write("bad.json", scenario.dump());
  const auto r = run_porca("validate " + file + " " + kScenarios + "plaza_150.json");
  EXPECT_EQ(r.status, 2);
  for (const char* field : {"/vehicle/max_speed", "/simulation/substeps", "/crowd/generators/0/cout", "/crowd/params/time_horizon"}) {
    EXPECT_NE(r.err.find(field), std::string::npos) << field << "\n" << r.err;
  }
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 4) << r.err;  // each once
  EXPECT_NE(r.out.find("ok " + kScenarios + "plaza_150.json"), std::string::npos);  // the next file still read
  // What only follows from another error is not repeated: bad bounds, and goals "outside" them.
  auto world = nlohmann::json::parse(read_text(kScenarios + "oncoming_crowd.json"));
  world["world"]["bounds"] = nlohmann::json::parse("[[5, 5], [0, 0]]");
  const auto w = run_porca("validate " + dir.write("world.json", world.dump()));
  EXPECT_EQ(w.status, 2);
  EXPECT_EQ(std::count(w.err.begin(), w.err.end(), '\n'), 1) << w.err;
  // A run still stops at the first, on one line.
  const auto run = run_porca("run --scenario " + file + " --planner const-speed --seed 1");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

TEST(RunCli, ListNamesScenariosPlannersAndModels) {
  const auto r = run_porca("list");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::set<std::string> named;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string kind, name;
    words >> kind >> name;
    named.insert(kind + " " + name);
  }
  for (const char* s : {"stationary_crowd", "oncoming_crowd", "plaza_150"}) EXPECT_TRUE(named.count(std::string("scenario ") + s)) << s;
  for (const planners::PlannerSpec* spec : planners::planner_specs()) {
    const auto& p = *spec;
    EXPECT_TRUE(named.count("planner " + p.name)) << p.name;
    for (const auto& f : p.params) {
      EXPECT_TRUE(named.count("--param " + p.name + "." + f.name)) << p.name << "." << f.name;
    }
  }
  for (const auto& m : sim::model_names()) EXPECT_TRUE(named.count("model " + m)) << m;
}

struct BadRun {
  const char* name;
  const char* file_text;  ///< Scenario file content; empty: use args as they are.
  const char* args;
  const char* expect;     ///< In the one-line message.
};

class RunCliBad : public ::testing::TestWithParam<BadRun> {};

TEST_P(RunCliBad, OneLineExitTwo) {
  TempDir dir;
  std::string args = GetParam().args;
  if (GetParam().file_text[0] != '\0') {
    const auto f = dir.write("s.json", GetParam().file_text);
    args = "validate " + f;
  }
  const auto r = run_porca(args);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(GetParam().expect), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

void PrintTo(const BadRun& b, std::ostream* os) { *os << b.name; }

INSTANTIATE_TEST_SUITE_P(
    Cases, RunCliBad,
    ::testing::Values(
        BadRun{"SyntaxError", "{\"world\": ", "", "not valid JSON"},
        BadRun{"NotAnObject", "[1, 2]", "", "s.json"},
        BadRun{"UnknownKeyViaValidate",
               R"({"world": {"bounds": [[0,0],[10,10]], "walls": []}})", "", "/world/walls"},
        BadRun{"UnknownPlanner", "", "run --scenario oncoming_crowd --planner teleport", "unknown planner 'teleport'"},
        BadRun{"UnknownScenario", "", "run --scenario nowhere --planner const-speed", "nowhere"},
        BadRun{"BadParam", "", "run --scenario oncoming_crowd --planner const-speed --param const-speed.sped=1",
               "const-speed.sped"},
        BadRun{"MalformedParam", "", "run --scenario oncoming_crowd --planner const-speed --param speed",
               "PLANNER.NAME=VALUE"},
        BadRun{"ParamOutOfRange", "", "run --scenario oncoming_crowd --planner const-speed --param const-speed.speed=7",
               "const-speed.speed"},
        BadRun{"NegativeSpeedFlag", "", "run --scenario oncoming_crowd --planner const-speed --speed -1", "--speed"},
        BadRun{"RenderNotATrace", "", "render /dev/null -o /tmp/x.svg", "/dev/null"},
        BadRun{"DespotNoScenarios", "", "run --scenario oncoming_crowd --planner pomdp-porca --param pomdp-porca.scenarios=0",
               "pomdp-porca.scenarios"},
        BadRun{"DespotNegativeBudget", "", "run --scenario oncoming_crowd --planner pomdp-porca --param pomdp-porca.time_per_move=-1",
               "pomdp-porca.time_per_move"},
        BadRun{"DespotUnknownModel", "", "run --scenario oncoming_crowd --planner pomdp-pref-vel --param pomdp-pref-vel.motion_model=sfm",
               "pomdp-pref-vel.motion_model"},
        BadRun{"DespotBenchBadProblem", "", "despot-bench --problem tiger --runs 1", "tiger"}));

}  // namespace
}  // namespace porca::testing

namespace porca::testing {
namespace {

TEST(PathCli, PrintsLengthNodesMsAndWritesThePath) {
  TempDir dir;
  const auto r = run_porca("path --scenario " + kScenarios + "plaza_150.json --out " + dir.file("p.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["length_m"].get<double>(), 38.0);  // at least the straight-line distance
  EXPECT_GT(j["nodes"].get<int>(), 0);
  EXPECT_TRUE(j.contains("ms"));
  const auto p = nlohmann::json::parse(read_text(dir.file("p.json")));
  EXPECT_GT(p["points"].size(), 100u);
}

TEST(PathCli, AnEnclosedGoalIsAnErrorNotAHang) {
  TempDir dir;
  const auto f = dir.write("s.json", R"({
    "world": {"bounds": [[0, 0], [20, 20]], "obstacles": [
      [[10, 10], [16, 10], [16, 11], [10, 11]], [[15, 11], [16, 11], [16, 16], [15, 16]],
      [[10, 15], [15, 15], [15, 16], [10, 16]], [[10, 11], [11, 11], [11, 15], [10, 15]]]},
    "vehicle": {"start": {"position": [3, 3]}, "goal": [13, 13]},
    "path": "plan",
    "crowd": {"pedestrians": [{"position": [19, 1], "intention": "stop"}]}})");
  for (const std::string cmd : {"path --scenario ", "run --planner const-speed --scenario "}) {
    const auto r = run_porca(cmd + f);
    EXPECT_EQ(r.status, 2) << cmd << r.err;
    EXPECT_NE(r.err.find("no path"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(RunCli, EveryBaselineRunsOnEveryScenario) {
  for (const char* planner : {"const-speed", "reactive", "dynamic-hybrid-astar"}) {
    for (const char* scenario : {"stationary_crowd", "oncoming_crowd", "plaza_150"}) {
      const auto r = run_porca(std::string("run --scenario ") + kScenarios + scenario +
                               ".json --planner " + planner + " --seed 2");
      ASSERT_EQ(r.status, 0) << planner << " " << scenario << r.err;
      const auto j = nlohmann::json::parse(r.out);
      EXPECT_EQ(j["planner"], planner);
      EXPECT_GT(j["decisions"].get<int>(), 0);
    }
  }
}

TEST(RunCli, TheAdaptivePomdpWithOneBehaviourIsPomdpPorcaWithTheModelLikelihood) {
  // With PORCA the only behaviour, the adaptive belief is the intention belief under the model
  // likelihood, and the search is POMDP-PORCA's: every step the same but the behaviours it traces.
  TempDir dir;
  const std::string base = "run --scenario " + kScenarios + "oncoming_crowd.json --seed 3 --set simulation.time_limit=8 ";
  ASSERT_EQ(run_porca(base + "--planner pomdp-adaptive --param pomdp-adaptive.prior_social_force=0 "
                             "--param pomdp-adaptive.prior_oblivious=0 --param pomdp-adaptive.prior_vehicle_blind=0 "
                             "--param pomdp-adaptive.safety_brake=false --trace " + dir.file("a.json")).status, 0);
  // The adaptive planner's own defaults (the belief's spread shrinks for slow motion, the
  // leaf resumes full speed, observation cells of 0.25 m): POMDP-PORCA's here too.
  ASSERT_EQ(run_porca(base + "--planner pomdp-porca --param pomdp-porca.belief_likelihood=model "
                             "--param pomdp-porca.belief_sigma_floor=0.2 --param pomdp-porca.leaf_value=resume "
                             "--param pomdp-porca.observation_cell=0.25 --trace " + dir.file("p.json")).status, 0);
  auto a = nlohmann::json::parse(read_text(dir.file("a.json")));
  const auto p = nlohmann::json::parse(read_text(dir.file("p.json")));
  ASSERT_EQ(a["steps"].size(), p["steps"].size());
  int traced = 0;
  for (auto& step : a["steps"]) {
    if (step.contains("decision") && step["decision"].contains("behaviours")) {
      for (const auto& b : step["decision"]["behaviours"]) {
        ASSERT_EQ(b[1].size(), 1u);
        EXPECT_NEAR(b[1][0].get<double>(), 1.0, 1e-12);  // a sum of the intentions' shares
      }
      step["decision"].erase("behaviours");
      ++traced;
    }
  }
  EXPECT_GT(traced, 10);
  EXPECT_EQ(a["steps"], p["steps"]);
  // With every behaviour, a run reports its belief in each.
  const auto r = run_porca(base + "--planner pomdp-adaptive --param pomdp-adaptive.prior_vehicle_blind=0.125");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto stats = nlohmann::json::parse(r.out)["planner_stats"];
  for (const char* k : {"p_porca", "p_social_force", "p_oblivious", "p_vehicle_blind"}) EXPECT_TRUE(stats.contains(k)) << stats.dump();
  // The safety brake: every override is a DECELERATE, and the statistic counts them. Overrides
  // are rare (a few per trial, at a standstill), so the first of a few short oncoming trials
  // that has one is read.
  int overrides = 0;
  for (int seed = 1; seed <= 8 && overrides == 0; ++seed) {
    const auto braked = run_porca("run --scenario " + kScenarios + "oncoming_crowd.json --seed " + std::to_string(seed) +
                                  " --planner pomdp-adaptive --set simulation.time_limit=14 --force --trace " +
                                  dir.file("s.json"));
    ASSERT_EQ(braked.status, 0) << braked.err;
    const auto trace = nlohmann::json::parse(read_text(dir.file("s.json")));
    for (const auto& step : trace["steps"]) {
      if (step.contains("decision") && step["decision"].value("safety_override", false)) {
        ++overrides;
        EXPECT_EQ(step["vehicle"]["action"], "DECELERATE");
      }
    }
    const auto result = nlohmann::json::parse(braked.out);
    EXPECT_NEAR(result["planner_stats"]["safety_overrides"].get<double>() * result["decisions"].get<double>(), overrides,
                1e-6) << "seed " << seed;
  }
  EXPECT_GT(overrides, 0) << "no override in eight short trials";
  const auto bad = run_porca(base + "--planner pomdp-adaptive --param pomdp-adaptive.prior_porca=0 "
                                    "--param pomdp-adaptive.prior_social_force=0 --param pomdp-adaptive.prior_oblivious=0 "
                                    "--param pomdp-adaptive.prior_vehicle_blind=0");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("at least one > 0"), std::string::npos) << bad.err;
}

TEST(RunCli, TheAdaptivePomdpKeepsClearOfANarrowPassageSomeoneStandsIn) {
  // A wall beside the path leaves 0.47 m between the footprint and it (x 6-9), and a person stands
  // 0.47 m off the footprint's other side there. The search alone would pass them; the rule holds
  // the vehicle before the stretch (its centre short of x = 4.58) for as long as they stand, and
  // every hold is a traced DECELERATE that the statistic counts. A small search: the rule does
  // not depend on it.
  auto scenario = nlohmann::json::parse(read_text(kScenarios + "oncoming_crowd.json"));
  scenario["world"]["obstacles"] = nlohmann::json::parse("[[[6, 0.9], [9, 0.9], [9, 3], [6, 3]]]");
  scenario["crowd"] = nlohmann::json::parse(R"({"model": "porca", "pedestrians": [{"position": [7.5, -1.2], "intention": "stop"}]})");
  scenario["simulation"]["time_limit"] = 12;
  TempDir dir;
  const std::string file = dir.write("passage.json", scenario.dump());
  const std::string base = "run --scenario " + file + " --seed 1 --planner pomdp-adaptive --param pomdp-adaptive.trials=10 "
                           "--param pomdp-adaptive.scenarios=20 --force ";
  const auto held = run_porca(base + "--trace " + dir.file("held.json"));
  ASSERT_EQ(held.status, 0) << held.err;
  const auto result = nlohmann::json::parse(held.out);
  EXPECT_LT(result["distance_m"].get<double>(), 4.58);
  int holds = 0;
  const auto trace = nlohmann::json::parse(read_text(dir.file("held.json")));
  for (const auto& step : trace["steps"]) {
    if (step.contains("decision") && step["decision"].value("keep_clear_hold", false)) {
      ++holds;
      EXPECT_EQ(step["vehicle"]["action"], "DECELERATE");
    }
  }
  EXPECT_GT(holds, 0);
  EXPECT_NEAR(result["planner_stats"]["keep_clear_holds"].get<double>() * result["decisions"].get<double>(), holds, 1e-6);
  const auto free = run_porca(base + "--param pomdp-adaptive.keep_clear=false");
  ASSERT_EQ(free.status, 0) << free.err;
  const auto passed = nlohmann::json::parse(free.out);
  EXPECT_GT(passed["distance_m"].get<double>(), 10.4);
  EXPECT_FALSE(passed["planner_stats"].contains("keep_clear_holds"));
}

}  // namespace
}  // namespace porca::testing
