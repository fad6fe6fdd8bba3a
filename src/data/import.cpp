#include "sim/model_spec.h"
#include "data/import.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "data/trajectories.h"
#include "models/vehicle_footprint.h"
#include "core/input_error.h"
#include "sim/scenario.h"
#include "core/text_format.h"

namespace porca::data {

namespace {

namespace fs = std::filesystem;
using models::Vec2;

// Choices of the import, each documented in docs/IMPORT.md.
constexpr double kPlannerPeriod = 1.0 / 3.0;  ///< s: the scenarios' decision period (3 Hz).
constexpr double kMovingSpeed = 0.2;          ///< m/s: slower throughout is a parked vehicle.
constexpr double kMinTravel = 1.0;            ///< m: a vehicle that moves less never moves.
constexpr double kGoalTolerance = 1.0;        ///< m: arrival, for us and for the human driver.
constexpr double kWaypointSpacing = 0.5;      ///< m: the fitted path's resolution.
constexpr int kSmoothingHalfWidth = 3;        ///< samples each side of the path's moving average.
constexpr double kExitClusterRadius = 3.0;    ///< m: end points this close are one exit.
constexpr double kBoundsMargin = 5.0;         ///< m around everything recorded.
constexpr double kPedestrianRadius = 0.3;     ///< m.

struct Pose {
  Vec2 position;
  double heading;
  double speed;
};

/// The clock of a clip: seconds from its first frame.
struct Clock {
  long long frame0 = 0;
  double fps = 1.0;
  double at(long long frame) const { return static_cast<double>(frame - frame0) / fps; }
};

Clock clip_clock(const Clip& clip) {
  long long first = std::numeric_limits<long long>::max();
  for (const auto& t : clip.pedestrians) first = std::min(first, t.frames.front());
  for (const auto& v : clip.vehicles) first = std::min(first, v.frames.front());
  return {first, static_cast<double>(clip.sample_step) / clip.sample_dt};
}

/// The footprint centre of a recorded vehicle row (the tracked point may sit off-centre).
Pose vehicle_row(const Clip& clip, const VehicleTrack& v, std::size_t r) {
  const Vec2 axis(std::cos(v.heading[r]), std::sin(v.heading[r]));
  return {v.position[r] - clip.vehicle_rear_offset * axis, v.heading[r], v.speed[r]};
}

/// The recorded vehicle at time t (linear between rows; t within its track).
Pose vehicle_at(const Clip& clip, const Clock& clock, const VehicleTrack& v, double t) {
  std::size_t k = 0;
  while (k + 2 < v.frames.size() && clock.at(v.frames[k + 1]) <= t) ++k;
  if (v.frames.size() == 1) return vehicle_row(clip, v, 0);
  const Pose a = vehicle_row(clip, v, k), b = vehicle_row(clip, v, k + 1);
  const double ta = clock.at(v.frames[k]), tb = clock.at(v.frames[k + 1]);
  const double s = std::clamp((t - ta) / (tb - ta), 0.0, 1.0);
  return {a.position + s * (b.position - a.position),
          a.heading + s * std::remainder(b.heading - a.heading, 2.0 * M_PI), a.speed + s * (b.speed - a.speed)};
}

double travelled(const VehicleTrack& v) {
  double d = 0.0;
  for (std::size_t i = 1; i < v.position.size(); ++i) d += (v.position[i] - v.position[i - 1]).norm();
  return d;
}

const VehicleTrack& choose_vehicle(const Clip& clip, const ImportConfig& c) {
  if (clip.vehicles.empty()) {
    throw InputError(c.data + ": the clip has no recorded vehicle (porca import needs one: the vci format's "
                              "_traj_veh_filtered.csv beside the pedestrian file)");
  }
  const VehicleTrack* chosen = nullptr;
  if (c.vehicle) {
    std::string ids;
    for (const auto& v : clip.vehicles) {
      if (v.id == *c.vehicle) chosen = &v;
      ids += (ids.empty() ? "" : ", ") + std::to_string(v.id);
    }
    if (!chosen) {
      throw InputError("--vehicle " + std::to_string(*c.vehicle) + ": no such vehicle in " + c.data +
                       " (vehicles: " + ids + ")");
    }
  } else {
    for (const auto& v : clip.vehicles) {
      if (!chosen || travelled(v) > travelled(*chosen)) chosen = &v;
    }
  }
  double vmax = 0.0;
  for (const double s : chosen->speed) vmax = std::max(vmax, std::fabs(s));
  if (travelled(*chosen) < kMinTravel || vmax < kMovingSpeed) {
    throw InputError(c.data + ": vehicle " + std::to_string(chosen->id) + " never moves (" +
                     format_double(travelled(*chosen)) + " m travelled, top speed " + format_double(vmax) +
                     " m/s; needs >= " + format_double(kMinTravel) + " m and >= " + format_double(kMovingSpeed) +
                     " m/s)" + (c.vehicle ? "" : ": it is the clip's farthest-travelling vehicle"));
  }
  return *chosen;
}

/// The path: the recorded centre positions in the window, smoothed by a moving average, every
/// kWaypointSpacing metres, from the start pose to the goal.
std::vector<Vec2> fit_path(const std::vector<Pose>& drive) {
  std::vector<Vec2> smooth;
  const int n = static_cast<int>(drive.size());
  for (int i = 0; i < n; ++i) {
    const int lo = std::max(0, i - kSmoothingHalfWidth), hi = std::min(n - 1, i + kSmoothingHalfWidth);
    Vec2 sum = Vec2::Zero();
    for (int j = lo; j <= hi; ++j) sum += drive[static_cast<std::size_t>(j)].position;
    smooth.push_back(sum / (hi - lo + 1));
  }
  std::vector<Vec2> out = {drive.front().position};
  for (const Vec2& p : smooth) {
    if ((p - out.back()).norm() >= kWaypointSpacing) out.push_back(p);
  }
  if ((drive.back().position - out.back()).norm() < 0.5 * kWaypointSpacing && out.size() > 1) out.pop_back();
  out.push_back(drive.back().position);
  return out;
}

nlohmann::json point(const Vec2& p) { return {p.x(), p.y()}; }

models::Footprint footprint(const Vec2& centre, double heading, double length, double width) {
  return models::Footprint(centre, Vec2(std::cos(heading), std::sin(heading)), 0.5 * length, 0.5 * width);
}

/// Index of the exit nearest to p.
int nearest_exit(const std::vector<Vec2>& exits, const Vec2& p) {
  int best = 0;
  for (std::size_t k = 1; k < exits.size(); ++k) {
    if ((exits[k] - p).norm() < (exits[static_cast<std::size_t>(best)] - p).norm()) best = static_cast<int>(k);
  }
  return best;
}

void check_config(const ImportConfig& c) {
  if (c.crowd != "replay" && c.crowd != "reactive") {
    throw InputError("--crowd " + c.crowd + ": unknown crowd (replay | reactive)");
  }
  (void)sim::model_spec(c.model, "--model");  // every registered model may move a reactive crowd
  if (c.format != "vci" && c.format != "ethucy" && c.format != "obsmat") {
    throw InputError("--format " + c.format + ": unknown format (vci | ethucy | obsmat)");
  }
  std::error_code ec;
  if (!fs::is_regular_file(c.data, ec)) throw InputError("--data " + c.data + ": no such file");
}

Clip read_clip(const ImportConfig& c) {
  return c.format == "vci"      ? read_vci(c.data, c.vci)
         : c.format == "obsmat" ? read_obsmat(c.data)
                                : read_ethucy(c.data);
}

/// The time window [t0, t1] (s on the clip's clock): --start and --duration within the vehicle's track.
std::pair<double, double> time_window(const ImportConfig& c, const Clock& clock, const VehicleTrack& ego) {
  const double v_first = clock.at(ego.frames.front()), v_last = clock.at(ego.frames.back());
  const double t0 = c.start.value_or(v_first);
  if (!std::isfinite(t0) || t0 < v_first || t0 >= v_last) {
    throw InputError("--start " + format_double(t0) + ": vehicle " + std::to_string(ego.id) + " of " + c.data +
                     " is recorded from " + format_double(v_first) + " s to " + format_double(v_last) + " s");
  }
  const double t1 = c.duration ? t0 + *c.duration : v_last;
  if (!std::isfinite(t1) || t1 - t0 < kPlannerPeriod) {
    throw InputError("--duration " + format_double(t1 - t0) + ": shorter than one planner period (" +
                     format_double(kPlannerPeriod) + " s)");
  }
  if (t1 > v_last + 1e-9) {
    throw InputError("--duration " + format_double(t1 - t0) + ": vehicle " + std::to_string(ego.id) +
                     " is recorded only to " + format_double(v_last) + " s, " + format_double(v_last - t0) +
                     " s after --start");
  }
  return {t0, t1};
}

/// Our vehicle's recorded drive in the window: its rows, with exact poses at both ends.
struct Drive {
  std::vector<Pose> poses;
  std::vector<double> t;  ///< s since the window's start.
  double human_time = 0.0;  ///< s: when the human came within kGoalTolerance of the end.
  double top_speed = 0.0;   ///< m/s.
  double length = 0.0;      ///< m.
  const Vec2& goal() const { return poses.back().position; }
};

Drive recorded_drive(const Clip& clip, const Clock& clock, const VehicleTrack& ego, double t0, double t1) {
  Drive d;
  d.poses = {vehicle_at(clip, clock, ego, t0)};
  d.t = {0.0};
  for (std::size_t r = 0; r < ego.frames.size(); ++r) {
    const double t = clock.at(ego.frames[r]);
    if (t > t0 + 1e-9 && t < t1 - 1e-9) {
      d.poses.push_back(vehicle_row(clip, ego, r));
      d.t.push_back(t - t0);
    }
  }
  d.poses.push_back(vehicle_at(clip, clock, ego, t1));
  d.t.push_back(t1 - t0);
  d.human_time = t1 - t0;
  for (const auto& p : d.poses) d.top_speed = std::max(d.top_speed, std::fabs(p.speed));
  for (std::size_t i = 0; i < d.poses.size(); ++i) {
    if ((d.poses[i].position - d.goal()).norm() <= kGoalTolerance) {
      d.human_time = std::max(d.t[i], kPlannerPeriod);
      break;
    }
  }
  for (std::size_t i = 1; i < d.poses.size(); ++i) d.length += (d.poses[i].position - d.poses[i - 1].position).norm();
  return d;
}

/// Bounds around everything recorded from the window's start on, with kBoundsMargin.
std::pair<Vec2, Vec2> bounds_around(const Clip& clip, const Clock& clock, const Drive& drive, double t0) {
  Vec2 lo = drive.poses.front().position, hi = lo;
  const auto grow = [&](const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& p : drive.poses) grow(p.position);
  for (const auto& t : clip.pedestrians) {
    for (std::size_t r = 0; r < t.frames.size(); ++r) {
      if (clock.at(t.frames[r]) >= t0) grow(t.position[r]);
    }
  }
  for (const auto& v : clip.vehicles) {
    for (const auto& p : v.position) grow(p);
  }
  return {lo - Vec2(kBoundsMargin, kBoundsMargin), hi + Vec2(kBoundsMargin, kBoundsMargin)};
}

/// The other vehicles: parked ones are obstacles unless they overlap our recorded drive (tracking
/// noise: the driver did not drive through them); moving ones replay their tracks.
struct OtherVehicles {
  std::vector<models::Polygon> obstacles;
  nlohmann::json moving = nlohmann::json::array();
  int dropped_parked = 0;
};

OtherVehicles other_vehicles(const Clip& clip, const Clock& clock, const VehicleTrack& ego, const Drive& drive,
                             double t0) {
  OtherVehicles out;
  for (const auto& v : clip.vehicles) {
    if (v.id == ego.id) continue;
    if (v.parked) {
      const Pose p = vehicle_row(clip, v, v.frames.size() / 2);
      const auto f = footprint(p.position, p.heading, clip.vehicle_length, clip.vehicle_width);
      bool overlaps = false;
      for (const auto& d : drive.poses) {
        overlaps = overlaps || models::footprints_overlap(
                                   f, footprint(d.position, d.heading, clip.vehicle_length, clip.vehicle_width));
      }
      if (overlaps) {
        ++out.dropped_parked;
        continue;
      }
      const Vec2 ax = f.axis * f.half_length, sd = models::perp(f.axis) * f.half_width;
      out.obstacles.push_back({p.position - ax - sd, p.position + ax - sd, p.position + ax + sd, p.position - ax + sd});
      continue;
    }
    nlohmann::json track = nlohmann::json::array();
    for (std::size_t r = 0; r < v.frames.size(); ++r) {
      const double t = clock.at(v.frames[r]);
      if (t < t0) continue;
      const Pose p = vehicle_row(clip, v, r);
      track.push_back({t - t0, p.position.x(), p.position.y(), p.heading, p.speed});
    }
    if (track.size() < 2) continue;
    out.moving.push_back({{"id", v.id}, {"length", clip.vehicle_length}, {"width", clip.vehicle_width}, {"track", track}});
  }
  return out;
}

/// A person recorded from the window's start on: the track and its rows in the window.
struct Person {
  const Track* track;
  std::vector<std::size_t> rows;
};

/// People with at least two rows in the window whose first position is clear of the obstacles
/// and (for those there from the start) of the vehicle's start footprint; and how many were not.
std::pair<std::vector<Person>, int> people_in_window(const Clip& clip, const Clock& clock, double t0,
                                                    const std::vector<models::Polygon>& obstacles,
                                                    const models::Footprint& start) {
  std::vector<Person> kept;
  int dropped = 0;
  for (const auto& t : clip.pedestrians) {
    Person p{&t, {}};
    for (std::size_t r = 0; r < t.frames.size(); ++r) {
      if (clock.at(t.frames[r]) >= t0 - 1e-9) p.rows.push_back(r);
    }
    if (p.rows.size() < 2) continue;
    const Vec2 first = t.position[p.rows.front()];
    const bool at_start = clock.at(t.frames[p.rows.front()]) - t0 <= 1e-9;
    const bool blocked = sim::inside_any_obstacle(obstacles, first) ||
                         sim::distance_to_obstacles(obstacles, first) < kPedestrianRadius ||
                         (at_start && start.distance(first) < kPedestrianRadius);
    if (blocked) {
      ++dropped;
    } else {
      kept.push_back(std::move(p));
    }
  }
  return {std::move(kept), dropped};
}

/// The exits: the people's end points clustered within kExitClusterRadius (running means), less
/// those inside a parked vehicle. The POMDP's belief ranges over these, never a person's own end.
std::vector<Vec2> exits_of(const std::vector<Person>& people, const std::vector<models::Polygon>& obstacles) {
  std::vector<Vec2> exits;
  std::vector<int> members;
  for (const auto& p : people) {
    const Vec2 end = p.track->position[p.rows.back()];
    std::size_t k = 0;
    while (k < exits.size() && (exits[k] - end).norm() > kExitClusterRadius) ++k;
    if (k == exits.size()) {
      exits.push_back(end);
      members.push_back(1);
    } else {
      ++members[k];
      exits[k] += (end - exits[k]) / members[k];
    }
  }
  std::erase_if(exits, [&](const Vec2& g) { return sim::inside_any_obstacle(obstacles, g); });
  return exits;
}

/// A replayed person: the recorded track from the window's start.
nlohmann::json replayed_person(const Person& p, const Clock& clock, double t0) {
  const Track& t = *p.track;
  nlohmann::json ped;
  nlohmann::json track = nlohmann::json::array();
  for (const std::size_t r : p.rows) track.push_back({clock.at(t.frames[r]) - t0, t.position[r].x(), t.position[r].y()});
  ped["track"] = std::move(track);
  return ped;
}

/// A reactive person: the recorded first state and end, the median recorded speed as preferred.
nlohmann::json reactive_person(const Person& p, const Clock& clock, double t0) {
  const Track& t = *p.track;
  std::vector<double> speeds;
  for (std::size_t k = 1; k < p.rows.size(); ++k) {
    const std::size_t a = p.rows[k - 1], b = p.rows[k];
    speeds.push_back((t.position[b] - t.position[a]).norm() / (clock.at(t.frames[b]) - clock.at(t.frames[a])));
  }
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(speeds.size() / 2), speeds.end());
  const double pref = std::min(speeds[speeds.size() / 2], 2.5);
  const double vmax = std::max(1.5, 1.25 * pref);
  const std::size_t r0 = p.rows.front();
  Vec2 v0 = t.has_velocity ? t.velocity[r0] : Vec2((t.position[p.rows[1]] - t.position[r0]) * clock.fps /
                                                   static_cast<double>(t.frames[p.rows[1]] - t.frames[r0]));
  // Within max_speed after rounding too (the scenario reader checks |v| <= max_speed).
  if (v0.norm() > vmax) v0 *= vmax * (1.0 - 1e-9) / v0.norm();
  nlohmann::json ped;
  ped["position"] = point(t.position[r0]);
  ped["velocity"] = point(v0);
  ped["appear_s"] = std::max(0.0, clock.at(t.frames[r0]) - t0);
  ped["goal"] = point(t.position[p.rows.back()]);
  ped["pref_speed"] = pref;
  ped["max_speed"] = vmax;
  return ped;
}

}  // namespace

nlohmann::json import_scenario(const ImportConfig& c) {
  check_config(c);
  const Clip clip = read_clip(c);
  const VehicleTrack& ego = choose_vehicle(clip, c);
  const Clock clock = clip_clock(clip);
  const auto [t0, t1] = time_window(c, clock, ego);
  const Drive drive = recorded_drive(clip, clock, ego, t0, t1);
  const double max_speed = std::clamp(std::ceil(drive.top_speed * 10.0) / 10.0, 0.5, 10.0);
  const std::vector<Vec2> waypoints = fit_path(drive.poses);
  const auto [lo, hi] = bounds_around(clip, clock, drive, t0);
  const OtherVehicles others = other_vehicles(clip, clock, ego, drive, t0);
  const auto start_footprint =
      footprint(drive.poses.front().position, drive.poses.front().heading, clip.vehicle_length, clip.vehicle_width);
  const auto [people, dropped_people] = people_in_window(clip, clock, t0, others.obstacles, start_footprint);
  const std::vector<Vec2> exits = exits_of(people, others.obstacles);

  nlohmann::json goals = nlohmann::json::array();
  for (const auto& e : exits) goals.push_back(point(e));
  nlohmann::json pedestrians = nlohmann::json::array();
  for (const auto& p : people) {
    nlohmann::json ped = c.crowd == "replay" ? replayed_person(p, clock, t0) : reactive_person(p, clock, t0);
    const Vec2 end = p.track->position[p.rows.back()];
    ped["intention"] = goals.empty() ? nlohmann::json("stop") : nlohmann::json(nearest_exit(exits, end));
    ped["radius"] = kPedestrianRadius;
    pedestrians.push_back(std::move(ped));
  }
  if (pedestrians.empty()) {
    throw InputError(c.data + ": no pedestrian is recorded for two or more rows from --start " + format_double(t0) +
                     " s on (clear of the vehicle's start and of parked vehicles)");
  }
  nlohmann::json obstacles = nlohmann::json::array();
  for (const auto& poly : others.obstacles) {
    nlohmann::json o = nlohmann::json::array();
    for (const auto& q : poly) o.push_back(point(q));
    obstacles.push_back(std::move(o));
  }

  const std::string stem = fs::path(c.data).filename().string();
  std::string clip_name = stem.substr(0, stem.find("_traj_ped"));
  nlohmann::json source = {{"file", c.data},
                           {"format", c.format},
                           {"vehicle", ego.id},
                           {"start_s", t0},
                           {"duration_s", t1 - t0},
                           {"crowd", c.crowd},
                           {"people", pedestrians.size()},
                           {"dropped_people", dropped_people},
                           {"dropped_parked_vehicles", others.dropped_parked}};
  if (c.crowd == "reactive") source["model"] = c.model;
  if (c.format == "vci") {
    source["dataset"] = clip.dataset;
    source["fps"] = clip.fps;
    source["dataset_from"] = c.vci.dataset == "auto" ? "the path" : "--dataset";
  }
  nlohmann::json vehicle_track = nlohmann::json::array();
  for (std::size_t i = 0; i < drive.poses.size(); ++i) {
    const Pose& d = drive.poses[i];
    vehicle_track.push_back({drive.t[i], d.position.x(), d.position.y(), d.heading, d.speed});
  }
  const Pose& start = drive.poses.front();
  nlohmann::json s;
  s["name"] = c.name.empty() ? clip_name + "_v" + std::to_string(ego.id) + "_" + c.crowd : c.name;
  s["description"] = "Imported from " + stem + ": vehicle " + std::to_string(ego.id) + ", " + format_double(t0) +
                     " s + " + format_double(t1 - t0) + " s, " + c.crowd + " crowd" +
                     (c.crowd == "reactive" ? " (" + c.model + ")" : "");
  s["world"] = {{"bounds", {point(lo), point(hi)}}, {"obstacles", obstacles}};
  s["goals"] = goals;
  s["vehicle"] = {{"length", clip.vehicle_length},
                  {"width", clip.vehicle_width},
                  {"wheelbase", 0.6 * clip.vehicle_length},
                  {"start", {{"position", point(start.position)}, {"heading", std::remainder(start.heading, 2.0 * M_PI)}}},
                  {"start_speed", std::clamp(start.speed, 0.0, max_speed)},
                  {"goal", point(drive.goal())},
                  {"goal_tolerance", kGoalTolerance},
                  {"max_speed", max_speed},
                  {"default_speed", std::clamp(drive.length / (t1 - t0), 0.1, max_speed)}};
  s["path"] = {{"waypoints", nlohmann::json::array()}};
  for (const auto& w : waypoints) s["path"]["waypoints"].push_back(point(w));
  s["crowd"] = {{"model", c.crowd == "reactive" ? c.model : "porca"},
                {"pedestrians", pedestrians},
                {"at_goal", "exit"},
                {"noise", c.crowd == "reactive" ? 0.05 : 0.0}};
  s["simulation"] = {{"time_limit", std::max(60.0, std::ceil(6.0 * drive.human_time))}};
  s["recording"] = {{"source", source},
                    {"human_travel_time_s", drive.human_time},
                    {"vehicle_track", vehicle_track},
                    {"vehicles", others.moving}};
  // What a run would reject is rejected here, before anything is written.
  (void)sim::parse_scenario(s, c.data + " (imported)", s["name"].get<std::string>());
  return s;
}

}  // namespace porca::data
