// Scenario files: the shipped ones validate; bad ones get one message naming the JSON path.
#include <string>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "sim_test_util.h"

namespace porca::testing {
namespace {

using nlohmann::json;

json valid() {
  json j = corridor_json(json::parse(R"({"pedestrians": [{"position": [8, 2], "intention": 1}],
    "generators": [{"region": [[3, -3], [12, 3]], "count": 5}]})"));
  j["world"]["obstacles"] = json::parse("[[[10, 5], [12, 5], [12, 7], [10, 7]]]");
  return j;
}

TEST(Scenario, EveryShippedScenarioValidatesAndPlacesItsCrowd) {
  const auto files = sim::shipped_scenarios();
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    const auto s = *sim::load_scenario(f);
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      Rng rng(seed);
      EXPECT_NO_THROW(sim::generate_crowd(s, rng));
    }
  }
}

TEST(Scenario, DefaultsAreThePapers) {
  const auto s = scenario_from(valid());
  EXPECT_DOUBLE_EQ(s.vehicle.length, 1.54);
  EXPECT_DOUBLE_EQ(s.vehicle.width, 0.87);
  EXPECT_DOUBLE_EQ(s.simulation.planner_period, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.simulation.time_limit, 360.0);
  EXPECT_EQ(s.crowd.model, "porca");
  EXPECT_DOUBLE_EQ(s.crowd.pedestrians[0].pref_speed, 1.2);
}

struct BadCase {
  const char* name;
  std::function<void(json&)> mutate;
  const char* path;  ///< Must appear in the message.
};

class ScenarioBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioBad, NamesFilePathAndValue) {
  json j = valid();
  GetParam().mutate(j);
  try {
    const auto s = scenario_from(j, "bad");
    Rng rng(0);
    sim::generate_crowd(s, rng);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.json"), std::string::npos) << m;
    EXPECT_NE(m.find(GetParam().path), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

void PrintTo(const BadCase& b, std::ostream* os) { *os << b.name; }

INSTANTIATE_TEST_SUITE_P(
    Cases, ScenarioBad,
    ::testing::Values(
        BadCase{"WrongType", [](json& j) { j["vehicle"]["max_speed"] = "fast"; }, "/vehicle/max_speed"},
        BadCase{"OutOfRange", [](json& j) { j["crowd"]["generators"][0]["count"] = 0; },
                "/crowd/generators/0/count"},
        BadCase{"NegativeSpeed", [](json& j) { j["vehicle"]["max_speed"] = -1; }, "/vehicle/max_speed"},
        BadCase{"UnknownKey", [](json& j) { j["vehicle"]["max_sped"] = 1; }, "/vehicle/max_sped"},
        BadCase{"UnknownTopKey", [](json& j) { j["simulaton"] = json::object(); }, "/simulaton"},
        BadCase{"NoPedestrians",
                [](json& j) { j["crowd"] = json::object(); }, "/crowd"},
        BadCase{"GoalInObstacle", [](json& j) { j["goals"][0] = json::array({11, 6}); }, "/goals/0"},
        BadCase{"VehicleGoalInObstacle", [](json& j) { j["vehicle"]["goal"] = json::array({11, 6}); },
                "/vehicle/goal"},
        BadCase{"VehicleStartsOnPedestrian",
                [](json& j) { j["crowd"]["pedestrians"][0]["position"] = json::array({0.2, 0}); },
                "/crowd/pedestrians/0/position"},
        BadCase{"VehicleStartsInObstacle",
                [](json& j) { j["world"]["obstacles"][0] = json::parse("[[-1,-1],[1,-1],[1,1],[-1,1]]"); },
                "/vehicle/start"},
        BadCase{"IntentionOutOfRange", [](json& j) { j["crowd"]["pedestrians"][0]["intention"] = 5; },
                "/crowd/pedestrians/0/intention"},
        BadCase{"BoundsInverted", [](json& j) { j["world"]["bounds"] = json::parse("[[5,5],[0,0]]"); },
                "/world/bounds"},
        BadCase{"ClockwiseObstacle",
                [](json& j) { j["world"]["obstacles"][0] = json::parse("[[10,5],[10,7],[12,7],[12,5]]"); },
                "/world/obstacles/0"},
        BadCase{"OneWaypoint", [](json& j) { j["path"]["waypoints"] = json::parse("[[0,0]]"); },
                "/path/waypoints"},
        BadCase{"PathWord", [](json& j) { j["path"] = "planned"; }, "/path"},
        BadCase{"ZeroSubsteps", [](json& j) { j["simulation"]["substeps"] = 0; }, "/simulation/substeps"},
        BadCase{"UnknownModel", [](json& j) { j["crowd"]["model"] = "boids"; }, "/crowd/model"},
        BadCase{"ReplayedOutsideBounds",
                [](json& j) { j["crowd"]["pedestrians"][0] = json::parse(R"({"track": [[0, 900, 900], [1, 900, 901]], "intention": "stop"})"); },
                "/crowd/pedestrians/0/track/0"},
        BadCase{"TrackTimeGoesBack",
                [](json& j) { j["crowd"]["pedestrians"][0] = json::parse(R"({"track": [[0, 1, 1], [0, 1, 2]], "intention": "stop"})"); },
                "/crowd/pedestrians/0/track/1/0"},
        BadCase{"RecordingWithoutSource",
                [](json& j) { j["recording"] = json::parse(R"({"human_travel_time_s": 3, "vehicle_track": [[0, 0, 0, 0, 0], [1, 1, 0, 0, 1]]})"); },
                "/recording"},
        BadCase{"NewGoalWithOneGoal",
                [](json& j) { j["crowd"]["at_goal"] = "new_goal"; j["goals"] = json::parse("[[20,5]]");
                              j["crowd"]["pedestrians"][0]["intention"] = 0; },
                "/crowd/at_goal"},
        BadCase{"TooDense", [](json& j) { j["crowd"]["generators"][0]["count"] = 500; },
                "/crowd/generators/0/count"},
        BadCase{"PointNotPair", [](json& j) { j["vehicle"]["goal"] = json::parse("[1,2,3]"); },
                "/vehicle/goal"},
        BadCase{"PedestrianOffMap", [](json& j) { j["crowd"]["pedestrians"][0]["position"] = json::array({50, 0}); },
                "/crowd/pedestrians/0/position"}));

std::string error_of(const std::function<void(json&)>& mutate) {
  json j = valid();
  mutate(j);
  try {
    (void)scenario_from(j, "bad");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Scenario, AMisspeltKeyIsNamedWithTheKeyItResembles) {
  // A required key misspelt: the typo is named, not the key as missing.
  EXPECT_NE(error_of([](json& j) {
              auto& g = j["crowd"]["generators"][0];
              g["cout"] = g["count"];
              g.erase("count");
            }).find("/crowd/generators/0/cout: unknown key 'cout', did you mean 'count'?"),
            std::string::npos);
  // An optional one: the suggestion beside the list of known keys.
  EXPECT_NE(error_of([](json& j) { j["vehicle"]["max_sped"] = 1; }).find("did you mean 'max_speed'?"), std::string::npos);
  // Nothing close: no guess.
  EXPECT_EQ(error_of([](json& j) { j["vehicle"]["colour"] = "red"; }).find("did you mean"), std::string::npos);
}

TEST(Scenario, AFileMayNameItsSchema) {
  EXPECT_EQ(error_of([](json& j) { j["$schema"] = "../docs/scenario.schema.json"; }), "accepted");
  EXPECT_NE(error_of([](json& j) { j["$schema"] = 3; }).find("/$schema"), std::string::npos);
}

TEST(Scenario, AGoalOutsideTheWorldShowsTheGoalAndTheBounds) {
  const std::string m = error_of([](json& j) { j["goals"][0] = json::array({500, 0}); });
  EXPECT_NE(m.find("[500,0]"), std::string::npos) << m;
  EXPECT_NE(m.find("/world/bounds [["), std::string::npos) << m;
}

}  // namespace
}  // namespace porca::testing
