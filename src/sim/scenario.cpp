#include "sim/model_spec.h"
#include "sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "models/vehicle_footprint.h"
#include "core/input_error.h"
#include "core/json_reader.h"
#include "sim/scenario_fields.h"
#include "core/text_format.h"

#ifndef PORCA_SOURCE_DIR
#define PORCA_SOURCE_DIR "."
#endif

namespace porca::sim {

namespace fs = std::filesystem;

bool inside_any_obstacle(const std::vector<models::Polygon>& obstacles, const Vec2& p) {
  for (const auto& poly : obstacles) {
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
      const Vec2& a = poly[i];
      const Vec2& b = poly[j];
      if ((a.y() > p.y()) != (b.y() > p.y()) &&
          p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
        inside = !inside;
      }
    }
    if (inside) return true;
  }
  return false;
}

double distance_to_obstacles(const std::vector<models::Polygon>& obstacles, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& poly : obstacles) {
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2& a = poly[i];
      const Vec2& b = poly[(i + 1) % poly.size()];
      best = std::min(best, std::sqrt(models::dist_sq_point_segment(a, b, p)));
    }
  }
  return best;
}

namespace {

void check_vehicle_start(const Scenario& s, const std::string& file) {
  const auto& veh = s.vehicle;
  const models::VehicleAgent va = vehicle_agent(veh, veh.start);
  // Footprint corners and centre against obstacles and bounds.
  const Vec2 axis(std::cos(va.heading), std::sin(va.heading));
  const Vec2 side = models::perp(axis);
  for (const double a : {-0.5, 0.0, 0.5}) {
    for (const double b : {-0.5, 0.0, 0.5}) {
      const Vec2 c = va.position + a * veh.length * axis + b * veh.width * side;
      if (!s.bounds.contains(c)) {
        throw InputError(file + ": /vehicle/start: the vehicle's footprint at (" +
                         std::to_string(c.x()) + ", " + std::to_string(c.y()) +
                         ") lies outside /world/bounds");
      }
      if (inside_any_obstacle(s.obstacles, c)) {
        throw InputError(file + ": /vehicle/start: the vehicle starts inside an obstacle");
      }
    }
  }
  for (const auto& poly : s.obstacles) {
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2& p = poly[i];
      if (models::distance_to_footprint(va, p) <= 0.0) {
        throw InputError(file + ": /vehicle/start: the vehicle starts overlapping an obstacle");
      }
    }
  }
  for (std::size_t i = 0; i < s.crowd.pedestrians.size(); ++i) {
    const auto& p = s.crowd.pedestrians[i];
    if (p.appear_s <= 0.0 && models::distance_to_footprint(va, p.position) < p.radius) {
      throw InputError(file + ": /crowd/pedestrians/" + std::to_string(i) +
                       "/position: the vehicle starts in collision with this pedestrian");
    }
  }
}

/// Does the vehicle's rectangle at `center` with unit heading `axis` overlap the polygon?
bool footprint_overlaps(const VehicleSpec& veh, const Vec2& center, const Vec2& axis,
                        const models::Polygon& poly) {
  const models::Footprint f(vehicle_agent(veh, {center, std::atan2(axis.y(), axis.x())}));
  const Vec2 side = models::perp(axis);
  // A polygon vertex inside the rectangle, a rectangle corner inside the polygon, or crossing edges.
  for (const auto& p : poly) {
    if (f.distance(p) <= 0.0) return true;
  }
  Vec2 corners[4];
  int k = 0;
  for (const double a : {-1.0, 1.0}) {
    for (const double b : {-1.0, 1.0}) corners[k++] = center + a * 0.5 * veh.length * axis + a * b * 0.5 * veh.width * side;
  }
  if (inside_any_obstacle({poly}, center)) return true;
  for (const auto& c : corners) {
    if (inside_any_obstacle({poly}, c)) return true;
  }
  const auto cross = [](const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    const double d1 = models::det(b - a, c - a), d2 = models::det(b - a, d - a);
    const double d3 = models::det(d - c, a - c), d4 = models::det(d - c, b - c);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
  };
  for (int i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < poly.size(); ++j) {
      if (cross(corners[i], corners[(i + 1) % 4], poly[j], poly[(j + 1) % poly.size()])) return true;
    }
  }
  return false;
}

/// A waypoint route must be drivable: it ends where the vehicle counts as arrived, and the
/// footprint, carried along it every 5 cm with its heading, stays inside the bounds and off every
/// obstacle (otherwise the vehicle would drive through a wall and "reach" its goal).
void check_waypoint_route(const Scenario& s, const std::string& file) {
  const auto& w = s.path.waypoints;
  if ((w.back() - s.vehicle.goal).norm() > s.vehicle.goal_tolerance) {
    throw InputError(file + ": /path/waypoints: the route ends at (" + std::to_string(w.back().x()) + ", " +
                     std::to_string(w.back().y()) + "), farther than /vehicle/goal_tolerance from /vehicle/goal");
  }
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const Vec2 d = w[i + 1] - w[i];
    const double len = d.norm();
    if (len < 1e-9) continue;
    const Vec2 axis = d / len;
    const int n = static_cast<int>(std::ceil(len / 0.05));
    if (n > 1000000) {
      throw InputError(file + ": /path/waypoints/" + std::to_string(i) + ": a segment longer than 50 km");
    }
    for (int k = 0; k <= n; ++k) {
      const Vec2 c = w[i] + (len * k / n) * axis;
      for (std::size_t o = 0; o < s.obstacles.size(); ++o) {
        if (footprint_overlaps(s.vehicle, c, axis, s.obstacles[o])) {
          throw InputError(file + ": /path/waypoints/" + std::to_string(i) + ": the vehicle's footprint on the segment to waypoint " +
                           std::to_string(i + 1) + " hits /world/obstacles/" + std::to_string(o) + " near (" +
                           std::to_string(c.x()) + ", " + std::to_string(c.y()) + ")");
        }
      }
      if (!s.bounds.contains(c)) {
        throw InputError(file + ": /path/waypoints/" + std::to_string(i) + ": the segment to waypoint " +
                         std::to_string(i + 1) + " leaves /world/bounds near (" + std::to_string(c.x()) + ", " +
                         std::to_string(c.y()) + ")");
      }
    }
  }
}

/// A trial must end in bounded time: its crowd times its physics steps is at most
/// kMaxAgentStepsPerTrial (docs/SCENARIOS.md), checked before anything runs.
void check_trial_size(const Scenario& s, const std::string& file) {
  double people = static_cast<double>(s.crowd.pedestrians.size());
  for (const auto& g : s.crowd.generators) people += static_cast<double>(g.count);
  const double steps = std::ceil(s.simulation.time_limit / s.simulation.physics_dt());
  if (people * steps > kMaxAgentStepsPerTrial) {
    throw InputError(file + ": /simulation/time_limit: " + format_double(s.simulation.time_limit) + " s of " +
                     format_double(people) + " pedestrians is " + format_double(people * steps) +
                     " pedestrian-steps; a trial may have at most " + format_double(kMaxAgentStepsPerTrial) +
                     " (about a quarter of an hour of world on one core): a shorter time_limit or a smaller crowd");
  }
}

}  // namespace

Scenario parse_scenario(const nlohmann::json& json, const std::string& file,
                        const std::string& name) {
  JsonValue root(json, file, "");
  if (!root.is_object()) root.fail("a scenario object");
  Scenario s;
  s.file = file;
  s.name = name;
  if (auto schema = root.find("$schema")) (void)schema->string();  // for editors; a string, else ignored
  scenario_fields().read(root, s);
  // Collecting every bad field (porca validate): the checks across sections below would only
  // repeat those errors on the defaults the failed fields kept.
  if (const auto* errors = InputErrorCollector::active(); errors && !errors->errors().empty()) {
    throw InputError(errors->errors().front());
  }

  check_vehicle_start(s, file);
  check_trial_size(s, file);
  if (!s.path.plan) check_waypoint_route(s, file);
  return s;
}

ScenarioPtr compile(Scenario spec) {
  spec.obstacle_set = std::make_shared<const models::ObstacleSet>(spec.obstacles);
  spec.crowd_model = make_model(spec.crowd.model, spec.crowd.params, spec.file, "/crowd/params");
  return std::make_shared<const Scenario>(std::move(spec));
}

ScenarioPtr load_scenario(const std::string& path) {
  const auto json = read_json_file(path);
  return compile(parse_scenario(json, path, fs::path(path).stem().string()));
}

std::string resolve_scenario_path(const std::string& name_or_path) {
  require_utf8(name_or_path, "scenario");
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  // Anything else that exists (a directory, a FIFO, a device) is the reader's to name.
  if (fs::exists(name_or_path, ec)) return name_or_path;
  for (const fs::path& dir : {fs::path("scenarios"), fs::path(PORCA_SOURCE_DIR) / "scenarios"}) {
    const fs::path p = dir / (name_or_path + ".json");
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  std::string known;
  for (const auto& f : shipped_scenarios()) known += (known.empty() ? "" : ", ") + fs::path(f).stem().string();
  throw InputError("scenario '" + name_or_path + "': no such file or shipped scenario (shipped: " +
                   known + ")");
}

std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const fs::path& dir : {fs::path("scenarios"), fs::path(PORCA_SOURCE_DIR) / "scenarios"}) {
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.path().extension() == ".json") out.push_back(e.path().string());
    }
    if (!out.empty()) break;
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace porca::sim
