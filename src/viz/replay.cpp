#include "viz/replay.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string_view>

#include "core/input_error.h"
#include "sim/trace.h"

namespace porca::viz {

namespace {

// The page, with the marker the data replaces (generated from replay_page.html by CMake).
constexpr std::string_view kPage =
#include "replay_page.inc"
    ;
constexpr std::string_view kDataMarker = "/*PORCA_REPLAY_DATA*/null";

int action_code(const nlohmann::json& a, const sim::TraceReader& r, const std::string& where) {
  if (a == "ACCELERATE") return 0;
  if (a == "MAINTAIN") return 1;
  if (a == "DECELERATE") return 2;
  r.fail(where, "expected ACCELERATE, MAINTAIN or DECELERATE");
}

nlohmann::json encode_map(const nlohmann::json& trace, const sim::TraceReader& r) {
  const auto& map = r.field(trace, "map", "trace");
  const auto& bounds = r.array(r.field(map, "bounds", "map"), "map.bounds", 2);
  nlohmann::json out;
  out["bounds"] = {r.point(bounds[0], "map.bounds[0]"), r.point(bounds[1], "map.bounds[1]")};
  if (!(out["bounds"][1][0].get<double>() > out["bounds"][0][0].get<double>()) ||
      !(out["bounds"][1][1].get<double>() > out["bounds"][0][1].get<double>())) {
    r.fail("map.bounds", "the upper corner must lie above and right of the lower one");
  }
  out["obstacles"] = nlohmann::json::array();
  std::size_t i = 0;
  for (const auto& poly : r.array(r.field(map, "obstacles", "map"), "map.obstacles")) {
    out["obstacles"].push_back(r.points(poly, "map.obstacles[" + std::to_string(i++) + "]"));
  }
  out["goals"] = r.points(r.field(map, "goals", "map"), "map.goals");
  const auto& v = r.field(map, "vehicle", "map");
  nlohmann::json vehicle;
  for (const char* key : {"length", "width", "goal_tolerance"}) {
    const double x = r.number(r.field(v, key, "map.vehicle"), std::string("map.vehicle.") + key);
    if (x < 0) r.fail(std::string("map.vehicle.") + key, "must be >= 0");
    vehicle[key] = sim::TraceReader::rounded(x, 1000);
  }
  vehicle["goal"] = r.point(r.field(v, "goal", "map.vehicle"), "map.vehicle.goal");
  out["vehicle"] = vehicle;
  return out;
}

std::string format_fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

/// A step's recorded vehicles, [id, x, y, heading, length, width] each, as integers (mm, mrad).
nlohmann::json recorded_vehicles(const nlohmann::json& list, const sim::TraceReader& r, const std::string& where) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : r.array(list, where)) {
    r.array(v, where + "[]", 6);
    nlohmann::json row = {r.integer(v[0], where + "[].id")};
    for (std::size_t i = 1; i < 6; ++i) row.push_back(sim::TraceReader::quantized(r.number(v[i], where + "[]"), 1000));
    out.push_back(std::move(row));
  }
  return out;
}

/// The human driver's recorded drive, [t, x, y, heading] each, as integers (ms, mm, mrad).
nlohmann::json human_drive(const nlohmann::json& track, const sim::TraceReader& r) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : r.array(track, "map.recorded_vehicle_track")) {
    r.array(v, "map.recorded_vehicle_track[]", 4);
    nlohmann::json row = nlohmann::json::array();
    for (std::size_t i = 0; i < 4; ++i) {
      row.push_back(sim::TraceReader::quantized(r.number(v[i], "map.recorded_vehicle_track[]"), 1000));
    }
    out.push_back(std::move(row));
  }
  return out;
}

// Pedestrian rows become tracks: one per pedestrian and run of consecutive steps, positions as
// cm deltas, velocities in cm/s, the hidden intention as a list of changes.
struct TrackBuilder {
  int id = 0;
  long long radius_mm = 0;
  std::size_t first = 0;
  std::size_t last = 0;
  long long x_cm = 0, y_cm = 0;
  nlohmann::json dx = nlohmann::json::array(), dy = nlohmann::json::array();
  nlohmann::json vx = nlohmann::json::array(), vy = nlohmann::json::array();
  nlohmann::json intention = nlohmann::json::array();
  int last_intention = -2;

  nlohmann::json done() const {
    return {{"id", id}, {"r", radius_mm}, {"first", first}, {"x", dx}, {"y", dy}, {"vx", vx},
            {"vy", vy}, {"intention", intention}};
  }
};

nlohmann::json encode_run(const nlohmann::json& trace, const std::string& source) {
  const sim::TraceReader r(source);
  sim::check_trace_format(trace, source);
  nlohmann::json run;
  run["map"] = encode_map(trace, r);
  const double dt = r.number(r.field(trace, "dt", "trace"), "dt");
  if (!(dt > 0)) r.fail("dt", "must be > 0");
  run["dt"] = dt;
  const auto& scenario = r.field(trace, "scenario", "trace");
  const auto& planner = r.field(trace, "planner", "trace");
  if (!scenario.is_string() || !planner.is_string()) r.fail("trace", "scenario and planner must be strings");
  const auto& seed = r.field(trace, "seed", "trace");
  run["title"] = scenario.get<std::string>() + " \u00b7 " + planner.get<std::string>() + " \u00b7 seed " +
                 (seed.is_number_unsigned() ? std::to_string(seed.get<unsigned long long>()) : seed.dump());

  std::map<int, long long> radius_mm;
  for (const auto& e : r.array(r.field(trace, "pedestrian_radii", "trace"), "pedestrian_radii")) {
    r.array(e, "pedestrian_radii[]", 2);
    const double radius = r.number(e[1], "pedestrian_radii[].radius");
    if (radius <= 0) r.fail("pedestrian_radii", "a radius must be > 0");
    radius_mm[r.integer(e[0], "pedestrian_radii[].id")] = sim::TraceReader::quantized(radius, 1000);
  }

  const auto& steps = r.array(r.field(trace, "steps", "trace"), "steps", 1);
  nlohmann::json t = nlohmann::json::array(), x = nlohmann::json::array(), y = nlohmann::json::array(),
                 heading = nlohmann::json::array(), speed = nlohmann::json::array(),
                 action = nlohmann::json::array(), clearance = nlohmann::json::array();
  nlohmann::json paths = nlohmann::json::array(), decisions = nlohmann::json::array(),
                 events = nlohmann::json::array(), tracks = nlohmann::json::array(),
                 others = nlohmann::json::array();
  paths.push_back({0, r.points(r.field(trace, "path", "trace"), "path")});
  std::map<int, TrackBuilder> open;
  double previous_t = -1;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const std::string where = "steps[" + std::to_string(k) + "]";
    const auto& step = steps[k];
    const double tk = r.number(r.field(step, "t", where), where + ".t");
    if (tk < previous_t) r.fail(where + ".t", "time goes backwards");
    previous_t = tk;
    t.push_back(sim::TraceReader::quantized(tk, 1000));
    const auto& v = r.field(step, "vehicle", where);
    x.push_back(sim::TraceReader::quantized(r.number(r.field(v, "x", where), where + ".vehicle.x"), 1000));
    y.push_back(sim::TraceReader::quantized(r.number(r.field(v, "y", where), where + ".vehicle.y"), 1000));
    heading.push_back(sim::TraceReader::quantized(r.number(r.field(v, "heading", where), where + ".vehicle.heading"), 1000));
    speed.push_back(sim::TraceReader::quantized(r.number(r.field(v, "speed", where), where + ".vehicle.speed"), 1000));
    action.push_back(action_code(r.field(v, "action", where), r, where + ".vehicle.action"));
    if (step.contains("clearance") && !step["clearance"].is_null()) {
      clearance.push_back(sim::TraceReader::quantized(r.number(step["clearance"], where + ".clearance"), 1000));
    } else {
      clearance.push_back(nullptr);
    }
    if (step.contains("path")) paths.push_back({k, r.points(step["path"], where + ".path")});
    if (step.contains("vehicles")) others.push_back(recorded_vehicles(step["vehicles"], r, where + ".vehicles"));

    std::set<int> collided;
    for (const auto& id : r.array(r.field(step, "collisions", where), where + ".collisions")) {
      collided.insert(r.integer(id, where + ".collisions[]"));
    }
    std::set<int> listed;
    for (const auto& id : r.array(r.field(step, "contacts", where), where + ".contacts")) {
      const int i = r.integer(id, where + ".contacts[]");
      if (listed.insert(i).second) {
        events.push_back({{"step", k}, {"kind", collided.count(i) ? "collision" : "contact"}, {"id", i}});
      }
    }
    for (int i : collided) {
      if (!listed.count(i)) events.push_back({{"step", k}, {"kind", "collision"}, {"id", i}});
    }

    if (step.contains("decision") && !step["decision"].is_null()) {
      const auto& d = step["decision"];
      nlohmann::json bounds = nlohmann::json::array(), beliefs = nlohmann::json::array();
      for (const auto& b : r.array(r.field(d, "bounds", where + ".decision"), where + ".decision.bounds")) {
        r.array(b, where + ".decision.bounds[]", 3);
        const int a = r.integer(b[0], where + ".decision.bounds[].action");
        if (a < 0 || a > 2) r.fail(where + ".decision.bounds[].action", "value " + std::to_string(a) + " outside [0, 2]");
        bounds.push_back({a, sim::TraceReader::rounded(r.number(b[1], where + ".decision.bounds[].lower"), 1000),
                          sim::TraceReader::rounded(r.number(b[2], where + ".decision.bounds[].upper"), 1000)});
      }
      for (const auto& b : r.array(r.field(d, "beliefs", where + ".decision"), where + ".decision.beliefs")) {
        r.array(b, where + ".decision.beliefs[]", 2);
        nlohmann::json p = nlohmann::json::array();
        for (const auto& q : r.array(b[1], where + ".decision.beliefs[].p", 1)) {
          const double pv = r.number(q, where + ".decision.beliefs[].p");
          if (pv < 0 || pv > 1) r.fail(where + ".decision.beliefs[].p", "value outside [0, 1]");
          p.push_back(sim::TraceReader::rounded(pv, 1000));
        }
        beliefs.push_back({r.integer(b[0], where + ".decision.beliefs[].id"), p});
      }
      decisions.push_back({k, bounds, beliefs});
    }

    std::set<int> seen;
    for (const auto& row : r.array(r.field(step, "pedestrians", where), where + ".pedestrians")) {
      const std::string pw = where + ".pedestrians[]";
      r.array(row, pw, 6);
      const int id = r.integer(row[0], pw + ".id");
      if (!seen.insert(id).second) r.fail(pw, "pedestrian " + std::to_string(id) + " listed twice");
      const long long px = sim::TraceReader::quantized(r.number(row[1], pw + ".x"), 100);
      const long long py = sim::TraceReader::quantized(r.number(row[2], pw + ".y"), 100);
      const int intention = row[5].is_string() ? -1 : r.integer(row[5], pw + ".hidden_intention");
      auto it = open.find(id);
      if (it != open.end() && it->second.last + 1 != k) {  // gone for a while: a new track
        tracks.push_back(it->second.done());
        open.erase(it);
        it = open.end();
      }
      if (it == open.end()) {
        TrackBuilder b;
        b.id = id;
        b.radius_mm = radius_mm.count(id) ? radius_mm[id] : 300;
        b.first = k;
        it = open.emplace(id, std::move(b)).first;
      }
      TrackBuilder& b = it->second;
      b.dx.push_back(px - b.x_cm);
      b.dy.push_back(py - b.y_cm);
      b.x_cm = px;
      b.y_cm = py;
      b.vx.push_back(sim::TraceReader::quantized(r.number(row[3], pw + ".vx"), 100));
      b.vy.push_back(sim::TraceReader::quantized(r.number(row[4], pw + ".vy"), 100));
      if (intention != b.last_intention) {
        b.intention.push_back({k, intention});
        b.last_intention = intention;
      }
      b.last = k;
    }
  }
  for (auto& [id, b] : open) tracks.push_back(b.done());
  run["t"] = t;
  run["vehicle"] = {{"x", x}, {"y", y}, {"heading", heading}, {"speed", speed}, {"action", action}};
  run["clearance"] = clearance;
  run["paths"] = paths;
  run["decisions"] = decisions;
  run["events"] = events;
  run["tracks"] = tracks;
  // Imported clips: the recorded vehicles at every step, and the human driver's drive.
  if (!others.empty()) {
    if (others.size() != steps.size()) r.fail("steps", "recorded vehicles in some steps but not all");
    run["others"] = others;
  }
  const auto& map = r.field(trace, "map", "trace");
  if (map.contains("recorded_vehicle_track")) run["human"] = human_drive(map["recorded_vehicle_track"], r);
  std::string outcome = "ended";
  if (trace.contains("result") && trace["result"].is_object()) {
    const auto& res = trace["result"];
    const bool reached = res.value("reached_goal", false), collided = res.value("collided", false);
    outcome = collided ? "collided" : reached ? "reached the goal" : "did not reach the goal";
    if (res.contains("human_travel_time_s") && res["human_travel_time_s"].is_number()) {
      const double human = res["human_travel_time_s"].get<double>();
      outcome += "; the human driver took " + format_fixed(human, 2) + " s";
      if (res.contains("time_vs_human") && res["time_vs_human"].is_number()) {
        outcome += " (ours " + format_fixed(res["time_vs_human"].get<double>(), 2) + "x)";
      }
    }
  }
  run["outcome"] = outcome;
  return run;
}

}  // namespace

std::string replay_html(const std::vector<ReplayTrace>& traces) {
  if (traces.empty() || traces.size() > 2) throw InputError("porca replay: give one or two traces");
  nlohmann::json data;
  data["runs"] = nlohmann::json::array();
  for (const auto& t : traces) data["runs"].push_back(encode_run(t.trace, t.source));
  // Inside <script>, "</script" or "<!--" in a string could end or confuse the element; '<'
  // occurs only inside JSON strings, where \u003c means the same.
  const std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string safe;
  safe.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      safe += "\\u003c";
    } else {
      safe += c;
    }
  }
  const std::size_t at = kPage.find(kDataMarker);
  std::string page;
  page.reserve(kPage.size() + safe.size());
  page.append(kPage.substr(0, at));
  page.append(safe);
  page.append(kPage.substr(at + kDataMarker.size()));
  return page;
}

}  // namespace porca::viz
