// The crowd world end to end: collisions, arrival times, obstacles, the stop intention,
// determinism.
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>
#include <omp.h>

#include "core/input_error.h"
#include "sim/scenario.h"
#include "sim/trial.h"
#include "sim/world.h"
#include "sim_test_util.h"

namespace porca::testing {
namespace {

using nlohmann::json;

// A world shares its compiled scenario; a spec must be compiled first (no reference to dangle).
static_assert(!std::is_constructible_v<sim::World, const sim::Scenario&, std::vector<sim::Pedestrian>, const sim::VehicleState&>);
static_assert(std::is_constructible_v<sim::World, sim::ScenarioPtr, std::vector<sim::Pedestrian>, const sim::VehicleState&>);

TEST(World, DrivingIntoAStandingPedestrianIsExactlyOneCollision) {
  // Pref-Vel with the stop intention never moves aside: the vehicle drives through it.
  const auto s = scenario_from(corridor_json(json::parse(R"({
    "model": "pref-vel", "noise": 0,
    "pedestrians": [{"position": [8, 0.1], "intention": "stop"}]})")));
  FixedSpeed planner(0.8);
  const auto r = sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 1);
  EXPECT_TRUE(r.reached_goal);
  EXPECT_EQ(r.collisions, 1);
  EXPECT_TRUE(r.collided);
  EXPECT_LT(r.min_clearance_m, 0.0);
}

TEST(World, APedestrianWalkingIntoAStoppedVehicleIsNotACollision) {
  const auto s = scenario_from(corridor_json(json::parse(R"({
    "model": "pref-vel", "noise": 0,
    "pedestrians": [{"position": [6, 0], "intention": 0}]})")));
  FixedSpeed planner(0.0);
  sim::Scenario limited = s;
  limited.simulation.time_limit = 15;
  const auto r = sim::run_trial(sim::compile(limited), planner, sim::waypoint_path(limited), 1);
  EXPECT_FALSE(r.reached_goal);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.contacts, 0);
  EXPECT_LT(r.min_clearance_m, 0.0);  // it did walk through the vehicle
}

/// Speeds by decision: schedule[k] at decision k, the last one after that.
class SpeedSchedule final : public sim::Planner {
 public:
  explicit SpeedSchedule(std::vector<double> schedule) : schedule_(std::move(schedule)) {}
  std::string_view name() const override { return "speed-schedule"; }
  sim::Command decide(const sim::Observation&, Rng&) override {
    sim::Command c;
    c.target_speed = schedule_[std::min(k_++, schedule_.size() - 1)];
    return c;
  }

 private:
  std::vector<double> schedule_;
  std::size_t k_ = 0;
};

// The cases of the stationary-crowd trial in which Box2D's step-late sensor contacts got it
// wrong: a 6.6 mm gap counted (at the next step's speed), a 16.7 mm overlap not counted.
TEST(World, ASixMillimetreGapBesideTheFlankIsNoContact) {
  const double lateral = 0.5 * 0.87 + 0.3 + 0.0066;
  json crowd = json::parse(R"({"model": "const-vel", "noise": 0, "pedestrians": []})");
  crowd["pedestrians"].push_back({{"position", {4.0, lateral}}, {"intention", "stop"}});
  const auto s = scenario_from(corridor_json(crowd));
  FixedSpeed planner(0.36);
  const auto r = sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 1);
  ASSERT_TRUE(r.reached_goal);
  EXPECT_EQ(r.contacts, 0);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_NEAR(r.min_clearance_m, 0.0066, 1e-6);
}

TEST(World, ASeventeenMillimetreOverlapIsACollisionWhateverTheNextSpeed) {
  // The front edge starts at x = 0.77 and advances 0.12 m per step at 0.36 m/s; after three
  // steps it overlaps the standing disc by 16.7 mm, then the vehicle almost stops (0.002 m/s).
  const double x = 0.77 + 0.3 + 3 * 0.12 - 0.0167;
  json crowd = json::parse(R"({"model": "const-vel", "noise": 0, "pedestrians": []})");
  crowd["pedestrians"].push_back({{"position", {x, 0.0}}, {"intention", "stop"}});
  auto s = scenario_from(corridor_json(crowd));
  s.simulation.time_limit = 3.0;
  SpeedSchedule planner({0.36, 0.36, 0.36, 0.002});
  const auto r = sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 1);
  EXPECT_EQ(r.collisions, 1);
  EXPECT_EQ(r.contacts, 1);
  EXPECT_NEAR(r.min_clearance_m, -0.0167 - 6 * 0.002 / 3, 1e-6);
}

TEST(World, AFastCrossingBetweenTwoStepEndsIsCaught) {
  // Relative to the vehicle (0.3 m/s), the pedestrian crosses the front-left corner at 2 m/s on
  // a line 0.28 m from it: clear of the footprint at both ends of the step (0.43 m), 2 cm deep in
  // it half-way.
  const double v = 0.3, dt = 1.0 / 3.0;
  const sim::Vec2 corner(0.77, 0.435);
  const sim::Vec2 diagonal = sim::Vec2(1, 1).normalized(), across = sim::Vec2(-1, 1).normalized();
  const sim::Vec2 relative = 2.0 * across;
  // Half-way through the first step the corner has moved by v dt / 2.
  const sim::Vec2 mid = corner + sim::Vec2(0.5 * v * dt, 0) + 0.28 * diagonal;
  const sim::Vec2 start = mid - 0.5 * dt * relative - sim::Vec2(0.5 * v * dt, 0);
  const sim::Vec2 velocity = relative + sim::Vec2(v, 0);
  json crowd = json::parse(R"({"model": "const-vel", "noise": 0, "pedestrians": []})");
  crowd["pedestrians"].push_back({{"position", {start.x(), start.y()}},
                                  {"velocity", {velocity.x(), velocity.y()}},
                                  {"intention", "stop"}, {"max_speed", 3.0}});
  auto s = scenario_from(corridor_json(crowd));
  s.simulation.time_limit = dt;
  sim::VehicleState vs;
  vs.pose = s.vehicle.start;
  vs.speed = v;
  Rng crowd_rng(1);
  sim::World world(sim::compile(s), sim::generate_crowd(s, crowd_rng), vs);
  EXPECT_GT(world.clearance(), 0.1);
  Rng rng(2);
  const auto& hits = world.step(v, 0.0, *sim::waypoint_path(s), rng);
  EXPECT_GT(world.clearance(), 0.1);  // clear again at the step's end
  EXPECT_EQ(world.last_contacts().size(), 1u);
  EXPECT_EQ(hits.size(), 1u);  // the corner met it from the front
  EXPECT_NEAR(world.last_min_clearance(), -0.02, 1e-6);
}

TEST(World, TouchedByAStandingVehicleThatDrivesOnIsOneCollision) {
  // The disc touches the front of a vehicle standing still (no contact), which then drives on
  // into it: the episode is judged at its first moving moment.
  json crowd = json::parse(R"({"model": "const-vel", "noise": 0, "pedestrians": []})");
  crowd["pedestrians"].push_back({{"position", {0.77 + 0.3 + 0.05, 0.0}}, {"intention", "stop"}});
  auto s = scenario_from(corridor_json(crowd));
  s.simulation.time_limit = 4.0;
  SpeedSchedule planner({0.3, 0.0, 0.0, 0.0, 0.6});
  const auto r = sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 1);
  EXPECT_EQ(r.collisions, 1);
  EXPECT_EQ(r.contacts, 1);
}

TEST(World, APedestrianCatchingUpFromBehindIsAContactNotACollision) {
  // Pref-Vel walks straight through the vehicle from behind, faster than it drives.
  json j = corridor_json(json::parse(R"({
    "model": "pref-vel", "noise": 0,
    "pedestrians": [{"position": [-2.5, 0], "intention": 0, "pref_speed": 1.4}]})"));
  j["goals"] = json::parse("[[20, 0]]");
  const auto s = scenario_from(j);
  FixedSpeed planner(0.4);
  const auto r = sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 1);
  EXPECT_GE(r.contacts, 1);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_FALSE(r.collided);
}

TEST(World, AClearPathTakesItsLengthOverMaxSpeedPlusTheAccelerationTime) {
  const auto s = scenario_from(corridor_json(json::parse(R"({
    "noise": 0, "pedestrians": [{"position": [-3, 7], "intention": "stop"}]})")));
  FixedAction planner(sim::SpeedAction::kAccelerate);
  const auto r = sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 1);
  ASSERT_TRUE(r.reached_goal);
  // 16 m less the 0.5 m tolerance at 1 m/s, plus the ramp: 0 -> 1 m/s in three 1/3 s steps
  // covers 2/3 m in 1 s, i.e. it costs 1/3 s; arrival is counted at the end of a step.
  const double expected = (16.0 - 0.5) / 1.0 + 1.0 / 3.0;
  EXPECT_GE(r.travel_time_s, expected - 1e-9);
  EXPECT_LE(r.travel_time_s, expected + 1.0 / 3.0 + 1e-9);
  EXPECT_EQ(r.accelerations, r.decisions);
  EXPECT_EQ(r.collisions, 0);
}

TEST(World, PedestriansNeverOverlapStaticObstacles) {
  // A crowd forced through a gap between two blocks, with the vehicle out of the way.
  json j = corridor_json(json::parse(R"({
    "model": "porca", "noise": 0.1, "at_goal": "new_goal",
    "generators": [{"region": [[-3, -7], [19, 7]], "count": 60, "start_moving": true}]})"));
  j["world"]["obstacles"] = json::parse(R"([
    [[6, -8], [9, -8], [9, -0.6], [6, -0.6]],
    [[6, 0.6], [9, 0.6], [9, 8], [6, 8]]])");
  j["goals"] = json::parse("[[-3, 0], [20, 0]]");
  j["vehicle"]["start"]["position"] = json::array({-2.5, -6});
  j["vehicle"]["goal"] = json::array({-2.5, -5});
  j["path"]["waypoints"] = json::parse("[[-2.5, -6], [-2.5, -5]]");
  j["simulation"]["time_limit"] = 60;
  const auto s = scenario_from(j);
  FixedSpeed planner(0.0);
  std::string trace;
  sim::TrialOptions opts;
  opts.trace = &trace;
  sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 7, opts);
  const auto t = json::parse(trace);
  int checked = 0;
  for (const auto& step : t["steps"]) {
    for (const auto& p : step["pedestrians"]) {
      const sim::Vec2 pos(p[1].get<double>(), p[2].get<double>());
      ASSERT_FALSE(sim::inside_any_obstacle(s.obstacles, pos)) << step["t"];
      // Box2D keeps a 0.005 m slop and a 0.01 m skin on chain edges.
      ASSERT_GE(sim::distance_to_obstacles(s.obstacles, pos), 0.3 - 0.02) << step["t"];
      ++checked;
    }
  }
  EXPECT_GT(checked, 60 * 170);
}

TEST(World, NewGoalsAreChosenAmongTheGeneratorsOwnGoals) {
  // Two groups shuttle between their own goals, west (0, 1) and east (2, 3); a third group has one
  // goal and stands once there. Nobody ever heads for another group's goal.
  json j = corridor_json(json::parse(R"({
    "model": "porca", "noise": 0, "at_goal": "new_goal", "goal_radius": 0.6,
    "generators": [{"region": [[-3, -6], [2, -2]], "count": 6, "goals": [0, 1], "start_moving": true},
                   {"region": [[12, 2], [18, 6]], "count": 6, "goals": [2, 3], "start_moving": true},
                   {"region": [[4, -6], [10, -3]], "count": 3, "goals": [4]}]})"));
  j["goals"] = json::parse("[[-3, -5], [2, -5], [13, 5], [18, 5], [8, -5]]");
  j["vehicle"]["start"]["position"] = json::array({6, 6});
  j["vehicle"]["goal"] = json::array({7, 6});
  j["path"]["waypoints"] = json::parse("[[6, 6], [7, 6]]");
  j["simulation"]["time_limit"] = 40;
  const auto s = scenario_from(j);
  FixedSpeed planner(0.0);
  std::map<int, std::set<int>> intentions;  // generator -> intentions seen
  sim::TrialOptions opts;
  opts.on_step = [&](const sim::World& w) {
    for (const auto& p : w.pedestrians()) intentions[p.id < 6 ? 0 : p.id < 12 ? 1 : 2].insert(p.intention);
  };
  sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 3, opts);
  EXPECT_EQ(intentions[0], (std::set<int>{0, 1}));  // both goals reached in turn
  EXPECT_EQ(intentions[1], (std::set<int>{2, 3}));
  EXPECT_EQ(intentions[2], (std::set<int>{4, sim::kStopIntention}));
}

TEST(World, TheStopIntentionStandsUntilTheVehicleComesCloseThenStepsAside) {
  const auto s = scenario_from(corridor_json(json::parse(R"({
    "model": "porca", "noise": 0,
    "pedestrians": [{"position": [8, 0.2], "intention": "stop"}]})")));
  FixedSpeed planner(0.6);
  std::string trace;
  sim::TrialOptions opts;
  opts.trace = &trace;
  const auto r = sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 1, opts);
  EXPECT_EQ(r.collisions, 0);
  const auto t = json::parse(trace);
  double max_far_motion = 0.0, max_lateral = 0.0;
  for (const auto& step : t["steps"]) {
    const auto& p = step["pedestrians"][0];
    const double moved = std::hypot(p[1].get<double>() - 8.0, p[2].get<double>() - 0.2);
    const double vehicle_gap = 8.0 - step["vehicle"]["x"].get<double>();
    if (vehicle_gap > 4.0) max_far_motion = std::max(max_far_motion, moved);
    max_lateral = std::max(max_lateral, std::fabs(p[2].get<double>() - 0.2));
  }
  EXPECT_LT(max_far_motion, 1e-6);  // stands still while the vehicle is far
  EXPECT_GT(max_lateral, 0.4);      // then steps out of the way
}

TEST(World, ARecordedVehicleInTheWayIsAVehicleContactNotACollision) {
  // A recorded car stands across the corridor at x = 8 for the whole trial; one pedestrian far
  // away. Driving through the car is one vehicle contact (counted apart), no pedestrian collision.
  auto j = corridor_json(json::parse(R"({"model": "pref-vel", "noise": 0,
    "pedestrians": [{"position": [2, 6], "intention": "stop"}]})"));
  j["recording"] = json::parse(R"({"source": {"file": "test"}, "human_travel_time_s": 20,
    "vehicle_track": [[0, 0, 0, 0, 0], [20, 16, 0, 0, 0.8]],
    "vehicles": [{"id": 7, "length": 2, "width": 1, "track": [[0, 8, 0, 1.5708, 0], [100, 8, 0, 1.5708, 0]]}]})");
  const auto s = scenario_from(j);
  FixedSpeed planner(0.8);
  std::string trace;
  sim::TrialOptions options;
  options.trace = &trace;
  const auto r = sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 1, options);
  EXPECT_TRUE(r.reached_goal);
  EXPECT_EQ(r.vehicle_contacts, 1);
  EXPECT_EQ(r.collisions, 0);
  ASSERT_TRUE(r.human_travel_time_s);
  EXPECT_NEAR(r.to_json()["time_vs_human"].get<double>(), r.travel_time_s / 20.0, 1e-12);
  int contact_steps = 0;  // the trace names recorded vehicle 7 on the one step of the contact
  const json parsed = json::parse(trace);
  for (const auto& step : parsed["steps"]) {
    if (step["vehicle_contacts"].empty()) continue;
    EXPECT_EQ(step["vehicle_contacts"], json::array({7}));
    ++contact_steps;
  }
  EXPECT_EQ(contact_steps, 1);
}

TEST(World, PeopleComeAndGo) {
  // One walks in at 2 s; one leaves at its goal (at_goal "exit"). Absent people are not observed.
  auto j = corridor_json(json::parse(R"({"model": "orca", "noise": 0, "at_goal": "exit",
    "pedestrians": [{"position": [10, 5], "intention": "stop", "appear_s": 2.0},
                    {"position": [-2, 4], "velocity": [1.2, 0], "goal": [1, 4], "intention": 1}]})"));
  const auto s = scenario_from(j);
  FixedSpeed planner(0.0);
  std::vector<std::pair<double, std::vector<bool>>> seen;
  sim::TrialOptions options;
  options.on_step = [&](const sim::World& w) {
    seen.push_back({w.time(), {w.pedestrians()[0].present, w.pedestrians()[1].present}});
  };
  sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), 1, options);
  for (const auto& [t, present] : seen) {
    if (t < 8.0) {
      EXPECT_EQ(present[0], t >= 2.0 - 1e-9) << t;
    }
    if (t > 5.0) {
      EXPECT_FALSE(present[1]) << t;  // 3 m at 1.2 m/s, then gone
    }
  }
  EXPECT_TRUE(seen.front().second[1]);
}

TEST(World, IdsAreLookedUpNotAssumedToBeIndices) {
  const auto s = scenario_from(corridor_json(json::parse(R"({"model": "orca",
    "pedestrians": [{"position": [10, 5], "intention": "stop"}, {"position": [12, -5], "intention": "stop"}]})")));
  Rng rng(1);
  auto crowd = sim::generate_crowd(s, rng);
  crowd[0].id = 40;
  crowd[1].id = 7;
  sim::VehicleState start;
  start.pose = s.vehicle.start;
  const sim::World w(sim::compile(s), crowd, start);
  EXPECT_EQ(w.index_of(40), std::optional<std::size_t>(0));
  EXPECT_EQ(w.index_of(7), std::optional<std::size_t>(1));
  EXPECT_FALSE(w.index_of(1));
  crowd[1].id = 40;
  EXPECT_THROW(sim::World(sim::compile(s), crowd, start), InputError);
}

TEST(World, SameSeedGivesAByteIdenticalTrace) {
  const auto s = *sim::load_scenario(sim::resolve_scenario_path("oncoming_crowd"));
  const auto trace_of = [&](std::uint64_t seed) {
    std::string trace;
    FixedSpeed planner(0.6);
    sim::TrialOptions options;
    options.trace = &trace;
    sim::run_trial(sim::compile(s), planner, sim::waypoint_path(s), seed, options);
    return trace;
  };
  const std::string a = trace_of(11);
  const std::string b = trace_of(11);
  const std::string c = trace_of(12);
  EXPECT_EQ(std::hash<std::string>{}(a), std::hash<std::string>{}(b));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(World, TrialsOnOneAndTwoThreadsAgree) {
  // The oncoming crowd's 30 people at a fixed speed: the world alone (whole benchmark runs with every
  // planner are compared across thread counts by BenchCli.OneAndTwoThreadsGiveTheSameSummary).
  const auto s = *sim::load_scenario(sim::resolve_scenario_path("oncoming_crowd"));
  const auto path = sim::waypoint_path(s);
  const auto trial = [&](int i) {
    FixedSpeed planner(0.6);
    return sim::run_trial(sim::compile(s), planner, path, 100 + static_cast<unsigned>(i)).to_json(false).dump();
  };
  const int n = 4;
  std::vector<std::string> one(n), two(n);
  for (int i = 0; i < n; ++i) one[static_cast<std::size_t>(i)] = trial(i);
#pragma omp parallel for num_threads(2) schedule(dynamic, 1)
  for (int i = 0; i < n; ++i) two[static_cast<std::size_t>(i)] = trial(i);
  EXPECT_EQ(one, two);
}

TEST(World, GeneratedCrowdsKeepTheirGapsAndIntentions) {
  const auto s = *sim::load_scenario(sim::resolve_scenario_path("stationary_crowd"));
  Rng rng(5);
  const auto crowd = sim::generate_crowd(s, rng);
  ASSERT_EQ(crowd.size(), static_cast<std::size_t>(s.crowd.generators.at(0).count));
  ASSERT_GT(crowd.size(), 1u);
  for (std::size_t i = 0; i < crowd.size(); ++i) {
    EXPECT_EQ(crowd[i].intention, sim::kStopIntention);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((crowd[i].agent.position - crowd[j].agent.position).norm(), 0.6 + 0.2 - 1e-12);
    }
  }
}

}  // namespace
}  // namespace porca::testing
