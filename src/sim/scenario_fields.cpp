#include "sim/model_spec.h"
#include "sim/scenario_fields.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "sim/crowd_file.h"
#include "core/input_error.h"
#include "core/text_format.h"

namespace porca::sim {

using core::above;
using core::FieldSpec;
using core::FieldTable;
using core::Fields;
using core::in;
using core::markdown_table;
using core::object_schema;

namespace {

using nlohmann::json;

/// s: the longest time a recorded track may span (far beyond any trial's time limit).
constexpr double kMaxTrackTime = 1e6;

// --- JSON schemas of the structured values -------------------------------------------------

json point_schema() {
  return {{"type", "array"},
          {"items", {{"type", "number"}, {"minimum", -kMaxCoordinate}, {"maximum", kMaxCoordinate}}},
          {"minItems", 2},
          {"maxItems", 2}};
}
json points_schema(int min_items) {
  return {{"type", "array"}, {"items", point_schema()}, {"minItems", min_items}};
}
json samples_schema(int width) {
  return {{"type", "array"},
          {"items", {{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", width}, {"maxItems", width}}},
          {"minItems", 2}};
}
json array_of(json items) { return {{"type", "array"}, {"items", std::move(items)}}; }

// --- Readers of the structured values --------------------------------------------------------

Box read_box(JsonValue v) {
  if (!v.is_array() || v.size() != 2) v.fail("a box [[x_min, y_min], [x_max, y_max]] (m)");
  Box b{v[0].point(), v[1].point()};
  if (!(b.max.x() > b.min.x() && b.max.y() > b.min.y())) {
    v.fail("a box [[x_min, y_min], [x_max, y_max]] with x_max > x_min and y_max > y_min");
  }
  return b;
}

std::vector<Vec2> read_points(JsonValue v, std::size_t min_count, const std::string& what) {
  if (!v.is_array() || v.size() < min_count) {
    v.fail("an array of at least " + std::to_string(min_count) + " " + what);
  }
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(v[i].point());
  return out;
}

int read_intention(JsonValue v, int goal_count) {
  if (v.is_string()) {
    if (v.string() == "stop") return kStopIntention;
    v.fail("\"stop\" or a goal index in [0, " + std::to_string(goal_count - 1) + "]");
  }
  if (goal_count == 0) v.fail("\"stop\" (the scenario has no goals)");
  return static_cast<int>(v.integer(0, goal_count - 1));
}

/// [[t, x, y, ...], ...]: at least two rows of `width` numbers, t strictly increasing from >= 0.
template <class Sample, class Fill>
std::vector<Sample> read_samples(JsonValue v, std::size_t width, const std::string& what, Fill fill) {
  if (!v.is_array() || v.size() < 2) v.fail("an array of at least two samples " + what);
  std::vector<Sample> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    JsonValue row = v[i];
    if (!row.is_array() || row.size() != width) row.fail("a sample " + what);
    Sample sample;
    sample.t = row[0].number(0.0, kMaxTrackTime);
    if (!out.empty() && !(sample.t > out.back().t)) {
      row[0].fail("a time after the previous sample's (" + format_double(out.back().t) + " s)");
    }
    fill(row, sample);
    out.push_back(sample);
  }
  return out;
}

Vec2 read_coordinates(JsonValue& row) {
  return {row[1].number(-kMaxCoordinate, kMaxCoordinate), row[2].number(-kMaxCoordinate, kMaxCoordinate)};
}

std::vector<TrackSample> read_track(JsonValue v) {
  return read_samples<TrackSample>(v, 3, "[t (s), x (m), y (m)]",
                                   [](JsonValue& row, TrackSample& s) { s.position = read_coordinates(row); });
}

std::vector<VehicleSample> read_vehicle_track(JsonValue v) {
  return read_samples<VehicleSample>(v, 5, "[t (s), x (m), y (m), heading (rad), speed (m/s)]",
                                     [](JsonValue& row, VehicleSample& s) {
                                       s.position = read_coordinates(row);
                                       s.heading = row[3].number(-4 * M_PI, 4 * M_PI);
                                       s.speed = row[4].number(-20.0, 20.0);
                                     });
}

template <class T>
void read_object(JsonValue v, const FieldTable<T>& table, T& out) {
  if (!v.is_object()) v.fail("an object");
  table.read(v, out);
}

// --- The tables ----------------------------------------------------------------------------------

const FieldTable<Pose>& start_fields() {
  using F = Fields<Pose>;
  static const FieldTable<Pose> table(Pose{}, {
      F::value("position", "[x, y]", point_schema(), "required",
               [](JsonValue& o, Pose& p) { p.position = o.at("position").point(); },
               "m: the footprint's centre; inside the bounds, clear of obstacles and pedestrians"),
      F::number("heading", "rad", in(-2 * M_PI, 2 * M_PI), &Pose::heading, "counter-clockwise from +x"),
  });
  return table;
}

const FieldTable<VehicleSpec>& vehicle_fields() {
  using F = Fields<VehicleSpec>;
  static const FieldTable<VehicleSpec> table(VehicleSpec{}, {
      F::number("length", "m", above(0.0, 20.0), &VehicleSpec::length, "footprint rectangle: the paper's scooter"),
      F::number("width", "m", above(0.0, 10.0), &VehicleSpec::width, "footprint rectangle"),
      F::number("wheelbase", "m", above(0.0, "length"), &VehicleSpec::wheelbase, "kinematic bicycle"),
      F::number("max_steer", "rad", above(0.0, 1.2), &VehicleSpec::max_steer, "steering limit of the bicycle"),
      F::value("start", "object (vehicle.start)", object_schema(start_fields().specs()), "required",
               [](JsonValue& o, VehicleSpec& s) { read_object(o.at("start"), start_fields(), s.start); },
               "the start pose"),
      F::value("goal", "[x, y]", point_schema(), "required",
               [](JsonValue& o, VehicleSpec& s) { s.goal = o.at("goal").point(); },
               "m: inside the bounds, outside every obstacle"),
      F::number("goal_tolerance", "m", above(0.0, 10.0), &VehicleSpec::goal_tolerance,
                "reached when the footprint's centre is this close to the goal"),
      F::number("max_speed", "m/s", above(0.0, 10.0), &VehicleSpec::max_speed,
                "the paper's vehicle (its section VI-C); the POMDP's v_max"),
      F::number("start_speed", "m/s", in(0.0, "max_speed"), &VehicleSpec::start_speed, "speed at the start"),
      F::number("acceleration", "m/s^2", above(0.0, 10.0), &VehicleSpec::acceleration,
                "one ACCELERATE or DECELERATE changes the speed by this x planner period"),
      F::number("control_noise", "m/s", in(0.0, 1.0), &VehicleSpec::control_noise,
                "std. dev. of the Gaussian error on the speed reached after every action (MAINTAIN and "
                "Const-Speed's target too), the same in the world and inside the POMDP"),
      F::choice("control_noise_model", {"when-moving", "additive"},
                [](const VehicleSpec& v) {
                  return std::string(v.control_noise_model == VehicleSpec::ControlNoise::kAdditive ? "additive"
                                                                                                 : "when-moving");
                },
                [](VehicleSpec& v, const std::string& w) {
                  v.control_noise_model = w == "additive" ? VehicleSpec::ControlNoise::kAdditive
                                                          : VehicleSpec::ControlNoise::kWhenMoving;
                },
                "where control_noise applies: when-moving to a commanded speed above zero only (a vehicle told "
                "to stand stands), additive to every command (a vehicle at rest under MAINTAIN creeps)"),
      F::number("lookahead", "m", above(0.0, 20.0), &VehicleSpec::lookahead,
                "pure pursuit's look-ahead at speed 0"),
      F::number("lookahead_gain", "s", in(0.0, 10.0), &VehicleSpec::lookahead_gain,
                "the look-ahead grows by this x speed"),
      F::number("default_speed", "m/s", above(0.0, "max_speed"), &VehicleSpec::default_speed,
                "Const-Speed's speed when neither the benchmark nor --speed sets it"),
  });
  return table;
}

FieldTable<PedestrianSpec> pedestrian_fields(int goal_count) {
  using F = Fields<PedestrianSpec>;
  const auto simulated = [](const PedestrianSpec& p) { return !p.replayed(); };
  return FieldTable<PedestrianSpec>(PedestrianSpec{}, {
      F::value("track", "[[t, x, y], ...]", samples_schema(3), "",
               [](JsonValue& o, PedestrianSpec& p) {
                 const auto track = o.find("track");
                 if (!track) return;
                 p.track = read_track(*track);
                 p.position = p.track.front().position;
                 p.appear_s = p.track.front().t;
                 const auto& [t0, x0] = p.track[0];
                 const auto& [t1, x1] = p.track[1];
                 p.velocity = (x1 - x0) / (t1 - t0);
               },
               "a replayed person (recorded crowds): at the track's position, linear between samples, from its "
               "first sample to its last; sees nobody; needs no position"),
      F::value("position", "[x, y]", point_schema(), "required (unless track)",
               [](JsonValue& o, PedestrianSpec& p) { p.position = o.at("position").point(); },
               "m: inside the bounds, clear of obstacles")
          .only_if(simulated),
      F::number("appear_s", "s", in(0.0, kMaxTrackTime), &PedestrianSpec::appear_s,
                "enters the scene at this time (recorded crowds)")
          .only_if(simulated),
      F::value("velocity", "[x, y]", point_schema(), "[0, 0]",
               [](JsonValue& o, PedestrianSpec& p) {
                 if (auto v = o.find("velocity")) p.velocity = v->point();
               },
               "m/s: the velocity at the start, no faster than max_speed"),
      F::value("goal", "[x, y]", point_schema(), "the intention's",
               [](JsonValue& o, PedestrianSpec& p) {
                 if (auto g = o.find("goal")) p.goal = g->point();
               },
               "m: walks here instead of the intention's goal; hidden from planners like the intention"),
      F::value("intention", "\"stop\" or a goal index", {{"oneOf", {{{"const", "stop"}}, {{"type", "integer"}, {"minimum", 0}}}}},
               "required",
               [goal_count](JsonValue& o, PedestrianSpec& p) { p.intention = read_intention(o.at("intention"), goal_count); },
               "the hidden intention"),
      F::number("radius", "m", above(0.0, 2.0), &PedestrianSpec::radius, "body disc"),
      F::number("max_speed", "m/s", above(0.0, 5.0), &PedestrianSpec::max_speed, "speed limit of the crowd model"),
      F::number("pref_speed", "m/s", in(0.0, "max_speed"), &PedestrianSpec::pref_speed, "walking speed toward the goal")
          .then([](JsonValue& o, const PedestrianSpec& p) {
            if (!p.replayed() && p.velocity.norm() > p.max_speed) {
              o.at("velocity").fail("a velocity no faster than the pedestrian's max_speed (" +
                                    std::to_string(p.max_speed) + " m/s)");
            }
          }),
  });
}

FieldTable<GeneratorSpec> generator_fields(int goal_count) {
  using F = Fields<GeneratorSpec>;
  return FieldTable<GeneratorSpec>(GeneratorSpec{}, {
      F::value("region", "[[x_min, y_min], [x_max, y_max]]", points_schema(2), "required",
               [](JsonValue& o, GeneratorSpec& g) { g.region = read_box(o.at("region")); },
               "m: where pedestrians start, drawn uniformly"),
      F::integer("count", in(1.0, 5000.0), &GeneratorSpec::count, "pedestrians drawn per trial").required(),
      F::number("stop_fraction", "", in(0.0, 1.0), &GeneratorSpec::stop_fraction,
                "share of pedestrians with the stop intention"),
      F::value("goals", "goal indices", array_of({{"type", "integer"}, {"minimum", 0}}), "all goals",
               [goal_count](JsonValue& o, GeneratorSpec& g) {
                 if (auto goals = o.find("goals")) {
                   if (!goals->is_array()) goals->fail("an array of goal indices");
                   for (std::size_t i = 0; i < goals->size(); ++i) {
                     if (goal_count == 0) (*goals)[i].fail("no goal index (the scenario has no goals)");
                     g.goals.push_back(static_cast<int>((*goals)[i].integer(0, goal_count - 1)));
                   }
                 } else {
                   for (int i = 0; i < goal_count; ++i) g.goals.push_back(i);
                 }
                 if (g.stop_fraction < 1.0 && g.goals.empty()) {
                   o.fail("a generator whose walkers have goals: set \"goals\" or \"stop_fraction\": 1");
                 }
               },
               "the goals the walkers choose among, uniformly"),
      F::number("radius", "m", above(0.0, 2.0), &GeneratorSpec::radius, "body disc"),
      F::number("max_speed", "m/s", above(0.0, 5.0), &GeneratorSpec::max_speed, "speed limit of the crowd model"),
      F::value("pref_speed", "m/s, or a range [min, max]",
               {{"oneOf", {{{"type", "number"}, {"minimum", 0}}, {{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", 2}, {"maxItems", 2}}}}},
               "1.2",
               [](JsonValue& o, GeneratorSpec& g) {
                 const auto ps = o.find("pref_speed");
                 if (!ps) return;
                 if (ps->is_array()) {
                   if (ps->size() != 2) ps->fail("a speed or a range [min, max] (m/s)");
                   g.pref_speed_min = (*ps)[0].number(0.0, g.max_speed);
                   g.pref_speed_max = (*ps)[1].number(g.pref_speed_min, g.max_speed);
                 } else {
                   g.pref_speed_min = g.pref_speed_max = ps->number(0.0, g.max_speed);
                 }
               },
               "walking speed, drawn uniformly from the range; within [0, max_speed]"),
      F::number("min_gap", "m", in(0.0, 10.0), &GeneratorSpec::min_gap, "free space between pedestrians at the start"),
      F::flag("start_moving", &GeneratorSpec::start_moving, "start at the preferred velocity instead of standing"),
  });
}

FieldTable<CrowdSpec> crowd_fields(const Scenario& context) {
  using F = Fields<CrowdSpec>;
  const int goal_count = static_cast<int>(context.goals.size());
  return FieldTable<CrowdSpec>(CrowdSpec{}, {
      F::choice("model", model_names(), &CrowdSpec::model, "the motion model that moves the simulated crowd (docs/MODELS.md)"),
      F::value("params", "object (crowd.params)", object_schema(crowd_param_specs()), "model defaults",
               [](JsonValue& o, CrowdSpec& c) {
                 if (auto p = o.find("params")) {
                   check_crowd_params(*p);
                   c.params = p->raw();
                 }
               },
               "every model's parameters: each model reads its own keys (docs/MODELS.md)"),
      F::value("pedestrians", "array (crowd.pedestrians[])", array_of(object_schema(pedestrian_fields(0).specs())), "[]",
               [&context, goal_count](JsonValue& o, CrowdSpec& c) {
                 const auto peds = o.find("pedestrians");
                 if (!peds) return;
                 if (!peds->is_array()) peds->fail("an array of pedestrians");
                 const auto table = pedestrian_fields(goal_count);
                 for (std::size_t i = 0; i < peds->size(); ++i) {
                   PedestrianSpec p;
                   read_object((*peds)[i], table, p);
                   if (!context.bounds.contains(p.position) || inside_any_obstacle(context.obstacles, p.position) ||
                       distance_to_obstacles(context.obstacles, p.position) < p.radius) {
                     // A replayed person's position is the first sample of its track.
                     const bool replayed = p.replayed() && !(*peds)[i].raw().contains("position");
                     const auto& at = replayed ? (*peds)[i].raw()["track"][0] : (*peds)[i].raw()["position"];
                     JsonValue(at, context.file, (*peds)[i].path() + (replayed ? "/track/0" : "/position"))
                         .fail("a position inside /world/bounds and clear of every obstacle");
                   }
                   c.pedestrians.push_back(std::move(p));
                 }
               },
               "explicit pedestrians"),
      F::value("generators", "array (crowd.generators[])", array_of(object_schema(generator_fields(0).specs())), "[]",
               [goal_count](JsonValue& o, CrowdSpec& c) {
                 if (auto gens = o.find("generators")) {
                   if (!gens->is_array()) gens->fail("an array of generators");
                   const auto table = generator_fields(goal_count);
                   for (std::size_t i = 0; i < gens->size(); ++i) {
                     GeneratorSpec g;
                     read_object((*gens)[i], table, g);
                     c.generators.push_back(std::move(g));
                   }
                 }
                 if (c.pedestrians.empty() && c.generators.empty()) {
                   o.fail("a crowd with at least one pedestrian (\"pedestrians\" or \"generators\")");
                 }
               },
               "random pedestrians, drawn per trial from its seed; at least one pedestrian in all"),
      F::choice("at_goal", {"stop", "new_goal", "exit"},
                [](const CrowdSpec& c) {
                  return std::string(c.at_goal == AtGoal::kStop ? "stop" : c.at_goal == AtGoal::kExit ? "exit" : "new_goal");
                },
                [](CrowdSpec& c, const std::string& w) {
                  c.at_goal = w == "stop" ? AtGoal::kStop : w == "exit" ? AtGoal::kExit : AtGoal::kNewGoal;
                },
                "on reaching its goal a pedestrian stands (the stop intention), walks to another of its own goals "
                "chosen uniformly (a generator's goals; every goal for an explicit pedestrian; one who has no other "
                "stands; needs >= 2 goals), or leaves the scene (recorded crowds)")
          .then([goal_count](JsonValue& o, const CrowdSpec& c) {
            if (c.at_goal == AtGoal::kNewGoal && goal_count < 2) {
              o.at("at_goal").fail("\"stop\" (\"new_goal\" needs at least two goals)");
            }
          }),
      F::number("goal_radius", "m", above(0.0, 10.0), &CrowdSpec::goal_radius,
                "a pedestrian this close to its goal has reached it"),
      F::number("noise", "m/s", in(0.0, 1.0), &CrowdSpec::noise,
                "std. dev. of the Gaussian added to each component of a walking pedestrian's preferred velocity "
                "every physics step (people do not walk on rails); none for the stop intention"),
      F::number("vehicle_clearance", "m", in(0.0, 100.0), &CrowdSpec::vehicle_clearance,
                "generated pedestrians start at least this far from the vehicle's start footprint"),
  });
}

const FieldTable<SimulationSpec>& simulation_fields() {
  using F = Fields<SimulationSpec>;
  static const FieldTable<SimulationSpec> table(SimulationSpec{}, {
      F::number("planner_period", "s", in(0.01, 10.0), &SimulationSpec::planner_period,
                "a decision every period (3 Hz, the paper's section III)"),
      F::integer("substeps", in(1.0, 100.0), &SimulationSpec::substeps,
                 "physics steps per planner period: physics dt = planner_period / substeps"),
      F::number("time_limit", "s", above(0.0, 1e6), &SimulationSpec::time_limit,
                "six minutes (the paper's success criterion); at most 1e6 physics steps"),
      F::number("collision_speed", "m/s", in(0.0, 10.0), &SimulationSpec::collision_speed,
                "a new vehicle-pedestrian contact is a collision only while the vehicle is faster than this")
          .then([](JsonValue& o, const SimulationSpec& s) {
            // A trial must end: at most kMaxTrialSteps physics steps.
            const double steps = s.time_limit / s.physics_dt();
            if (steps > kMaxTrialSteps) {
              const std::string why = "a time limit of at most " + std::to_string(kMaxTrialSteps) +
                                      " physics steps (planner_period / substeps each); this one is " +
                                      std::to_string(static_cast<long long>(steps)) + " steps";
              if (o.has("time_limit")) o.at("time_limit").fail(why);
              o.fail(why + " (the default time_limit)");
            }
          }),
  });
  return table;
}

const FieldTable<RecordedVehicle>& recorded_vehicle_fields() {
  using F = Fields<RecordedVehicle>;
  static const FieldTable<RecordedVehicle> table(RecordedVehicle{}, {
      F::integer("id", in(0.0, 1e9), &RecordedVehicle::id, "the recording's id").required(),
      F::number("length", "m", above(0.0, 20.0), &RecordedVehicle::length, "footprint rectangle"),
      F::number("width", "m", above(0.0, 10.0), &RecordedVehicle::width, "footprint rectangle"),
      F::value("track", "[[t, x, y, heading, speed], ...]", samples_schema(5), "required",
               [](JsonValue& o, RecordedVehicle& v) { v.track = read_vehicle_track(o.at("track")); },
               "its recorded drive; present from its first sample to its last"),
  });
  return table;
}

const FieldTable<Recording>& recording_fields() {
  using F = Fields<Recording>;
  static const FieldTable<Recording> table(Recording{}, {
      F::value("source", "object", {{"type", "object"}}, "required",
               [](JsonValue& o, Recording& r) {
                 JsonValue source = o.at("source");
                 if (!source.is_object()) source.fail("an object naming the recording (file, format, window)");
                 r.source = source.raw();
               },
               "the recording's file, format, vehicle id and time window, for people (docs/IMPORT.md)"),
      F::number("human_travel_time_s", "s", above(0.0, kMaxTrackTime), &Recording::human_travel_time_s,
                "when the recorded (human-driven) vehicle came within goal_tolerance of the goal")
          .required(),
      F::value("vehicle_track", "[[t, x, y, heading, speed], ...]", samples_schema(5), "required",
               [](JsonValue& o, Recording& r) { r.vehicle_track = read_vehicle_track(o.at("vehicle_track")); },
               "our vehicle's recorded drive, for drawing"),
      F::value("vehicles", "array (recording.vehicles[])", array_of(object_schema(recorded_vehicle_fields().specs())), "[]",
               [](JsonValue& o, Recording& r) {
                 const auto others = o.find("vehicles");
                 if (!others) return;
                 if (!others->is_array()) others->fail("an array of recorded vehicles");
                 for (std::size_t i = 0; i < others->size(); ++i) {
                   RecordedVehicle v;
                   read_object((*others)[i], recorded_vehicle_fields(), v);
                   r.vehicles.push_back(std::move(v));
                 }
               },
               "the other recorded vehicles: avoided by pedestrians, seen by planners; contacts with them count "
               "as vehicle_contacts"),
  });
  return table;
}

const FieldTable<Scenario>& world_fields() {
  using F = Fields<Scenario>;
  static const FieldTable<Scenario> table(Scenario{}, {
      F::value("bounds", "[[x_min, y_min], [x_max, y_max]]", points_schema(2), "required",
               [](JsonValue& o, Scenario& s) { s.bounds = read_box(o.at("bounds")); },
               "m: the walled area; pedestrians cannot leave it"),
      F::value("obstacles", "array of polygons [[x, y], ...]", array_of(points_schema(3)), "[]",
               [](JsonValue& o, Scenario& s) {
                 const auto obs = o.find("obstacles");
                 if (!obs) return;
                 if (!obs->is_array()) obs->fail("an array of polygons");
                 for (std::size_t i = 0; i < obs->size(); ++i) {
                   JsonValue poly = (*obs)[i];
                   s.obstacles.push_back(read_points(poly, 3, "points [x, y] (a counter-clockwise polygon)"));
                   validate_polygon(s.obstacles.back(), s.file + ": " + poly.path());
                 }
               },
               "static obstacles: each >= 3 vertices, counter-clockwise, positive area; may be non-convex"),
  });
  return table;
}

std::string format_point(const Vec2& p) { return "[" + format_double(p.x()) + ", " + format_double(p.y()) + "]"; }

void check_inside_world(JsonValue v, const Scenario& s, const Vec2& p) {
  if (!s.bounds.contains(p)) {
    v.fail("a goal inside /world/bounds [" + format_point(s.bounds.min) + ", " + format_point(s.bounds.max) + "]");
  }
  if (inside_any_obstacle(s.obstacles, p)) v.fail("a goal outside every obstacle");
}

PathSpec read_path(JsonValue path) {
  PathSpec out;
  if (path.is_string()) {
    if (path.one_of({"plan"}) == "plan") out.plan = true;
  } else if (path.is_object()) {
    out.waypoints = read_points(path.at("waypoints"), 2, "waypoints [x, y]");
    path.finish();
  } else {
    path.fail("\"plan\" or {\"waypoints\": [[x, y], ...]}");
  }
  return out;
}

}  // namespace

const FieldTable<Scenario>& scenario_fields() {
  using F = Fields<Scenario>;
  static const FieldTable<Scenario> table(Scenario{}, {
      F::text("name", &Scenario::name, "the name results use").shown("the file stem"),
      F::text("description", &Scenario::description, "one line, shown by porca list"),
      F::value("world", "object (world)", object_schema(world_fields().specs()), "required",
               [](JsonValue& o, Scenario& s) { read_object(o.at("world"), world_fields(), s); }, "the map"),
      F::value("goals", "array of [x, y]", points_schema(0), "[]",
               [](JsonValue& o, Scenario& s) {
                 const auto goals = o.find("goals");
                 if (!goals) return;
                 if (!goals->is_array()) goals->fail("an array of points [x, y]");
                 for (std::size_t i = 0; i < goals->size(); ++i) {
                   const Vec2 g = (*goals)[i].point();
                   check_inside_world((*goals)[i], s, g);
                   s.goals.push_back(g);
                 }
               },
               "m: the intentions' goal points, indexed from 0; inside the bounds, outside every obstacle")
          .needing({"world"}),
      F::value("vehicle", "object (vehicle)", object_schema(vehicle_fields().specs()), "required",
               [](JsonValue& o, Scenario& s) {
                 JsonValue v = o.at("vehicle");
                 read_object(v, vehicle_fields(), s.vehicle);
                 check_inside_world(v.at("goal"), s, s.vehicle.goal);
               },
               "our vehicle")
          .needing({"world"}),
      F::value("path", "\"plan\" or {\"waypoints\": [[x, y], ...]}",
               {{"oneOf", {{{"const", "plan"}},
                           {{"type", "object"}, {"additionalProperties", false}, {"required", {"waypoints"}},
                            {"properties", {{"waypoints", points_schema(2)}}}}}}},
               "required", [](JsonValue& o, Scenario& s) { s.path = read_path(o.at("path")); },
               "the vehicle's path: a polyline (>= 2 points) or hybrid A* from start to goal, re-planned every "
               "planner period")
          .needing({"world", "vehicle"}),
      F::value("crowd", "object (crowd)", object_schema(crowd_fields(Scenario{}).specs()), "required",
               [](JsonValue& o, Scenario& s) { read_object(o.at("crowd"), crowd_fields(s), s.crowd); },
               "the pedestrians and their model")
          .needing({"world", "goals"}),
      F::value("simulation", "object (simulation)", object_schema(simulation_fields().specs()), "defaults",
               [](JsonValue& o, Scenario& s) {
                 if (auto sim = o.find("simulation")) read_object(*sim, simulation_fields(), s.simulation);
               },
               "the clock and the collision rule"),
      F::value("recording", "object (recording)", object_schema(recording_fields().specs()), "none",
               [](JsonValue& o, Scenario& s) {
                 if (auto rec = o.find("recording")) {
                   s.recording.emplace();
                   read_object(*rec, recording_fields(), *s.recording);
                 }
               },
               "marks an imported scenario (docs/IMPORT.md)")
          .needing({"world"}),
  });
  return table;
}

std::vector<std::pair<std::string, std::vector<FieldSpec>>> scenario_field_specs() {
  return {
      {"scenario", scenario_fields().specs()},
      {"world", world_fields().specs()},
      {"vehicle", vehicle_fields().specs()},
      {"vehicle.start", start_fields().specs()},
      {"crowd", crowd_fields(Scenario{}).specs()},
      {"crowd.params", crowd_param_specs()},
      {"crowd.pedestrians[]", pedestrian_fields(0).specs()},
      {"crowd.generators[]", generator_fields(0).specs()},
      {"simulation", simulation_fields().specs()},
      {"recording", recording_fields().specs()},
      {"recording.vehicles[]", recorded_vehicle_fields().specs()},
  };
}

double scenario_value(const Scenario& scenario, const std::string& field) {
  const auto find = [&field](const auto& table, const auto& part, const std::string& prefix) -> std::optional<double> {
    if (field.rfind(prefix, 0) != 0) return std::nullopt;
    for (const auto& f : table.fields()) {
      if (f.get && f.spec.name == field.substr(prefix.size())) return f.get(part);
    }
    return std::nullopt;
  };
  if (const auto x = find(vehicle_fields(), scenario.vehicle, "vehicle.")) return *x;
  if (const auto x = find(simulation_fields(), scenario.simulation, "simulation.")) return *x;
  throw std::logic_error("scenario_value: no numeric scenario field '" + field + "'");
}

nlohmann::json scenario_schema() {
  json s = object_schema(scenario_fields().specs(), "A porca scenario file (docs/SCENARIOS.md)");
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  // A file may name its schema, for editors' completion (parse_scenario reads and ignores it).
  s["properties"]["$schema"] = {{"type", "string"}, {"description", "the schema this file follows (ignored by porca)"}};
  return s;
}

}  // namespace porca::sim
