// A scenario: the immutable model of a trial (docs/DESIGN.md, "the one idea"), read once from a
// JSON file and validated. Everything that changes during a trial lives in TrialState (world.h).
// Units, ranges, defaults and meanings of the file's fields are their entries in
// scenario_fields.cpp (docs/SCENARIOS.md's tables are made from them); the initialisers below are
// the defaults those entries use.
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/motion_model.h"
#include "models/obstacle_set.h"

namespace porca::sim {

using models::Vec2;

struct Box {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
};

struct Pose {
  Vec2 position = Vec2::Zero();  ///< m: centre of the footprint.
  double heading = 0.0;          ///< rad, counter-clockwise from +x.
};

/// The most physics steps one trial may take (time_limit / physics_dt): a bound that makes every
/// trial end in a few minutes of wall time at worst (the paper's 360 s at 1/3 s is 1,080).
inline constexpr long long kMaxTrialSteps = 1000000;

/// The intention "stop": preferred velocity zero (paper §V-B4).
inline constexpr int kStopIntention = -1;

struct VehicleSpec {
  double length = 1.54;         ///< m: the paper's scooter.
  double width = 0.87;          ///< m.
  double wheelbase = 1.0;       ///< m: bicycle model.
  double max_steer = 0.6;       ///< rad: steering limit of the bicycle model.
  Pose start;                   ///< Required.
  double start_speed = 0.0;     ///< m/s.
  Vec2 goal = Vec2::Zero();     ///< m. Required.
  double goal_tolerance = 0.5;  ///< m: reached when the centre is this close to goal.
  double max_speed = 1.0;       ///< m/s: the paper's vehicle (§VI-C).
  /// m/s^2: speed change of one ACCELERATE/DECELERATE over one planner period.
  double acceleration = 1.0;
  /// m/s: standard deviation of the Gaussian error on each speed change.
  double control_noise = 0.02;
  /// Where that error applies (docs/SCENARIOS.md):
  ///  - kWhenMoving (the default): to a commanded speed above zero only. A vehicle told to stand
  ///    (MAINTAIN at rest, or braking to a stop) stands: its brake holds, as a real one does.
  ///  - kAdditive: to every command. Half the time a vehicle at rest under MAINTAIN creeps off at
  ///    a few hundredths of a m/s, which is enough to touch a person standing beside it.
  enum class ControlNoise { kWhenMoving, kAdditive };
  ControlNoise control_noise_model = ControlNoise::kWhenMoving;
  /// m: pure-pursuit look-ahead at speed 0; grows by lookahead_gain * speed.
  double lookahead = 1.5;
  double lookahead_gain = 1.0;  ///< s.
  /// m/s: the speed of const-speed when none is given.
  double default_speed = 0.6;
};

/// Our vehicle as pedestrians and the planners' models see it: the spec's footprint at `pose`,
/// moving at `speed` (m/s) along its heading. The one place this is built.
inline models::VehicleAgent vehicle_agent(const VehicleSpec& spec, const Pose& pose, double speed = 0.0) {
  models::VehicleAgent v;
  v.position = pose.position;
  v.heading = pose.heading;
  v.velocity = speed * Vec2(std::cos(pose.heading), std::sin(pose.heading));
  v.length = spec.length;
  v.width = spec.width;
  return v;
}

struct PathSpec {
  bool plan = false;           ///< "plan": hybrid A* from start to goal, re-planned online.
  std::vector<Vec2> waypoints; ///< Otherwise: a polyline from the start to the goal (m).
};

/// A recorded position (recorded crowds, docs/IMPORT.md).
struct TrackSample {
  double t = 0.0;                ///< s since the trial began, >= 0, increasing along a track.
  Vec2 position = Vec2::Zero();  ///< m.
};

struct PedestrianSpec {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  int intention = kStopIntention;  ///< A goal index, or kStopIntention.
  double pref_speed = 1.2;         ///< m/s: the paper's walking speed.
  double radius = 0.3;             ///< m.
  double max_speed = 1.5;          ///< m/s.
  /// s, >= 0: enters the scene at this time (recorded people come and go). 0: from the start.
  double appear_s = 0.0;
  /// m: walks to this point instead of the intention's goal (an imported reactive person's
  /// recorded end). Hidden like the intention: planners only know the scenario's goals.
  std::optional<Vec2> goal;
  /// A replayed person (>= 2 samples): is where the recording says at every step (linear between
  /// samples), sees nobody, is present from the first sample to the last. Empty: simulated.
  std::vector<TrackSample> track;
  bool replayed() const { return !track.empty(); }
};

/// kExit: a person who reaches the goal leaves the scene (recorded crowds).
enum class AtGoal { kStop, kNewGoal, kExit };

struct GeneratorSpec {
  Box region;                     ///< Where pedestrians start (m).
  int count = 0;                  ///< Pedestrians drawn per trial.
  double stop_fraction = 0.0;     ///< share with the stop intention.
  std::vector<int> goals;         ///< Goal indices the others choose among (uniformly).
  double pref_speed_min = 1.2;    ///< m/s: preferred speed drawn uniformly in [min, max].
  double pref_speed_max = 1.2;
  double radius = 0.3;            ///< m.
  double max_speed = 1.5;         ///< m/s.
  double min_gap = 0.2;           ///< m, >= 0: free space between pedestrians at the start.
  bool start_moving = false;      ///< Start at the preferred velocity instead of standing.
};

struct CrowdSpec {
  std::string model = "porca";    ///< Motion model of the simulated crowd.
  /// Every model's parameters (crowd.params, sim/model_spec.h): an object each model reads its
  /// own keys from; empty: every model's defaults.
  nlohmann::json params = nlohmann::json::object();
  std::vector<PedestrianSpec> pedestrians;
  std::vector<GeneratorSpec> generators;
  AtGoal at_goal = AtGoal::kStop;
  double goal_radius = 0.5;       ///< m: a pedestrian this close to its goal has reached it.
  /// m/s: standard deviation of the Gaussian added to each preferred velocity component
  /// every physics step (people do not walk in straight lines).
  double noise = 0.05;
  /// m, >= 0: generated pedestrians keep this gap from the vehicle's start footprint.
  double vehicle_clearance = 1.0;
};

struct SimulationSpec {
  double planner_period = 1.0 / 3.0;  ///< s: decisions at 3 Hz (paper §III).
  int substeps = 3;                   ///< Physics steps per planner period, >= 1.
  double time_limit = 360.0;          ///< s: six minutes (paper §VI-B).
  /// m/s: a new vehicle-pedestrian contact counts as a collision only while the vehicle moves
  /// faster than this (a pedestrian walking into a stopped vehicle is not the vehicle's fault).
  double collision_speed = 0.05;
  double physics_dt() const { return planner_period / substeps; }
};

/// A recorded vehicle pose.
struct VehicleSample {
  double t = 0.0;                ///< s since the trial began, increasing.
  Vec2 position = Vec2::Zero();  ///< m: centre of the footprint.
  double heading = 0.0;          ///< rad.
  double speed = 0.0;            ///< m/s.
};

/// A recorded vehicle other than ours: it drives its recorded track (present from its first
/// sample to its last), pedestrians avoid it, planners see it and cannot influence it.
struct RecordedVehicle {
  long long id = 0;
  double length = 4.5;  ///< m.
  double width = 1.8;   ///< m.
  std::vector<VehicleSample> track;  ///< >= 2 samples.
};

/// What an imported scenario keeps of its recording (porca import; docs/IMPORT.md).
struct Recording {
  nlohmann::json source;  ///< File, format, vehicle id, time window, crowd kind: for people.
  /// s, > 0: when the recorded (human-driven) vehicle came within goal_tolerance of the goal.
  double human_travel_time_s = 0.0;
  std::vector<VehicleSample> vehicle_track;  ///< Our vehicle's recorded drive, for drawing.
  std::vector<RecordedVehicle> vehicles;     ///< The other recorded vehicles.
};

struct Scenario {
  std::string name;  ///< File stem unless the file names it.
  std::string file;
  std::string description;
  Box bounds;
  std::vector<models::Polygon> obstacles;
  std::vector<Vec2> goals;  ///< The intentions' goal points.
  VehicleSpec vehicle;
  PathSpec path;
  CrowdSpec crowd;
  SimulationSpec simulation;
  std::optional<Recording> recording;  ///< Imported scenarios only.

  // Derived by compile(), shared by every trial; null in a spec that is not compiled.
  std::shared_ptr<const models::ObstacleSet> obstacle_set;
  std::shared_ptr<const models::MotionModel> crowd_model;
};

/// A compiled scenario: frozen, with its derived parts built, and shared by every world,
/// planner and context that uses it. They hold this pointer, so none can outlive the scenario.
using ScenarioPtr = std::shared_ptr<const Scenario>;

/// A validated spec, frozen: builds the parts every trial shares (the obstacle partition and
/// the crowd model) from the spec's fields, so that an edited spec compiles to what it says.
ScenarioPtr compile(Scenario spec);

/// Reads, validates and compiles a scenario file; throws InputError naming file, JSON path,
/// value and what is allowed.
ScenarioPtr load_scenario(const std::string& path);
/// Reads and validates parsed JSON into an editable spec, not yet compiled (`file` names it in
/// messages; `name` is used when JSON has none).
Scenario parse_scenario(const nlohmann::json& json, const std::string& file,
                        const std::string& name);

/// The most pedestrian-steps (pedestrians x physics steps to time_limit) a trial may have: a
/// bound on one trial's time (about a quarter of an hour of world on one core), checked by
/// parse_scenario.
inline constexpr double kMaxAgentStepsPerTrial = 1e9;

/// Resolves a scenario argument: an existing path, or a name looked up as scenarios/NAME.json
/// under the current directory and then the source tree's scenarios/. Throws InputError.
std::string resolve_scenario_path(const std::string& name_or_path);
/// The scenario files shipped in scenarios/ (sorted).
std::vector<std::string> shipped_scenarios();

/// Does the point lie inside (or on) any obstacle polygon?
bool inside_any_obstacle(const std::vector<models::Polygon>& obstacles, const Vec2& p);
/// Distance from a point to the nearest obstacle edge (infinity without obstacles).
double distance_to_obstacles(const std::vector<models::Polygon>& obstacles, const Vec2& p);

}  // namespace porca::sim
