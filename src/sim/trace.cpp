#include "sim/trace.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/input_error.h"
#include "core/text_format.h"
#include "sim/world.h"

namespace porca::sim {

namespace {

/// Shortest text of a value stored in single precision (Box2D's positions): short traces.
void append_float(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(x));
  out.append(buf, r.ptr);
}
void append_int(std::string& out, long long x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

const char* action_name(SpeedAction a) {
  switch (a) {
    case SpeedAction::kAccelerate: return "ACCELERATE";
    case SpeedAction::kDecelerate: return "DECELERATE";
    case SpeedAction::kMaintain: return "MAINTAIN";
  }
  return "MAINTAIN";
}

void append_path(std::string& out, const Path& path) {
  out += '[';
  for (std::size_t i = 0; i < path.points().size(); ++i) {
    if (i) out += ',';
    out += '[';
    append_double(out, path.points()[i].x());
    out += ',';
    append_double(out, path.points()[i].y());
    out += ']';
  }
  out += ']';
}

void begin_trace(std::string& out, const Scenario& s, const std::string& planner,
                 std::uint64_t seed, const Path& path, const World& world) {
  nlohmann::json map;
  map["bounds"] = {{s.bounds.min.x(), s.bounds.min.y()}, {s.bounds.max.x(), s.bounds.max.y()}};
  map["obstacles"] = nlohmann::json::array();
  for (const auto& poly : s.obstacles) {
    nlohmann::json p = nlohmann::json::array();
    for (const auto& v : poly) p.push_back({v.x(), v.y()});
    map["obstacles"].push_back(p);
  }
  map["goals"] = nlohmann::json::array();
  for (const auto& g : s.goals) map["goals"].push_back({g.x(), g.y()});
  if (s.recording) {
    // The human driver's drive on the same clip, drawn beside ours (porca render, replay).
    nlohmann::json track = nlohmann::json::array();
    for (const auto& v : s.recording->vehicle_track) track.push_back({v.t, v.position.x(), v.position.y(), v.heading});
    map["recorded_vehicle_track"] = std::move(track);
    map["recording"] = s.recording->source;
  }
  map["vehicle"] = {{"length", s.vehicle.length},
                    {"width", s.vehicle.width},
                    {"wheelbase", s.vehicle.wheelbase},
                    {"max_speed", s.vehicle.max_speed},
                    {"goal", {s.vehicle.goal.x(), s.vehicle.goal.y()}},
                    {"goal_tolerance", s.vehicle.goal_tolerance}};
  out += std::string("{\"format\":\"") + kTraceFormat + "\",\"scenario\":";
  out += nlohmann::json(s.name).dump();
  out += ",\"planner\":";
  out += nlohmann::json(planner).dump();
  out += ",\"seed\":" + std::to_string(seed);
  out += ",\"dt\":";
  append_double(out, s.simulation.physics_dt());
  out += ",\"map\":" + map.dump();
  // What it takes to recompute every contact from the trace alone (docs/SCENARIOS.md, "trace").
  out += ",\"collision_speed\":";
  append_double(out, s.simulation.collision_speed);
  out += ",\"pedestrian_radii\":[";
  for (std::size_t i = 0; i < world.pedestrians().size(); ++i) {
    const auto& p = world.pedestrians()[i];
    if (i) out += ',';
    out += '[';
    append_int(out, p.id);
    out += ',';
    append_double(out, p.agent.radius);
    out += ']';
  }
  out += ']';
  out += ",\"path\":";
  append_path(out, path);
  out += ",\"pedestrian_fields\":[\"id\",\"x\",\"y\",\"vx\",\"vy\",\"hidden_intention\","
         "\"hidden_patience\"],\"steps\":[\n";
}

}  // namespace

void append_step(std::string& out, bool first, const World& w, SpeedAction action,
                 const std::vector<int>& hits, const std::vector<int>& contacts, const Path* new_path,
                 const nlohmann::json& decision) {
  if (!first) out += ",\n";
  out += "{\"t\":";
  append_double(out, w.time());
  const auto& v = w.vehicle();
  out += ",\"vehicle\":{\"x\":";
  append_double(out, v.pose.position.x());
  out += ",\"y\":";
  append_double(out, v.pose.position.y());
  out += ",\"heading\":";
  append_double(out, v.pose.heading);
  out += ",\"speed\":";
  append_double(out, v.speed);
  out += ",\"steering\":";
  append_double(out, v.steering);
  out += ",\"action\":\"";
  out += action_name(action);
  out += "\"},\"pedestrians\":[";
  bool first_ped = true;
  for (const auto& p : w.pedestrians()) {
    if (!p.present) continue;
    if (!first_ped) out += ',';
    first_ped = false;
    out += '[';
    append_int(out, p.id);
    out += ',';
    append_float(out, p.agent.position.x());
    out += ',';
    append_float(out, p.agent.position.y());
    out += ',';
    append_float(out, p.agent.velocity.x());
    out += ',';
    append_float(out, p.agent.velocity.y());
    out += ',';
    if (p.intention == kStopIntention) {
      out += "\"stop\"";
    } else {
      append_int(out, p.intention);
    }
    out += ',';
    append_double(out, p.agent.patience);
    out += ']';
  }
  out += "],\"collisions\":[";
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (i) out += ',';
    append_int(out, hits[i]);
  }
  out += "],\"contacts\":[";
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (i) out += ',';
    append_int(out, contacts[i]);
  }
  out += "],\"clearance\":";
  if (std::isfinite(w.last_min_clearance())) {
    append_double(out, w.last_min_clearance());
  } else {
    out += "null";
  }
  if (w.scenario().recording) {
    // The recorded vehicles present: [id, x, y, heading, length, width]; and our new contacts.
    out += ",\"vehicles\":[";
    for (std::size_t i = 0; i < w.other_vehicles().size(); ++i) {
      const auto& o = w.other_vehicles()[i];
      if (i) out += ',';
      out += '[';
      append_int(out, w.other_vehicle_ids()[i]);
      for (const double x : {o.position.x(), o.position.y(), o.heading, o.length, o.width}) {
        out += ',';
        append_double(out, x);
      }
      out += ']';
    }
    out += "],\"vehicle_contacts\":[";
    for (std::size_t i = 0; i < w.last_vehicle_contacts().size(); ++i) {
      if (i) out += ',';
      append_int(out, w.last_vehicle_contacts()[i]);
    }
    out += ']';
  }
  if (new_path) {
    out += ",\"path\":";
    append_path(out, *new_path);
  }
  if (!decision.is_null()) {
    out += ",\"decision\":";
    out += decision.dump();
  }
  out += '}';
}

void start_trace(std::string& trace, const Scenario& s, const std::string& planner, std::uint64_t seed,
                 const Path& path, const World& world) {
  trace.clear();
  // Room for every step up front (untouched pages cost nothing): growing a megabytes-long string
  // by doubling copied it again and again.
  const double steps = s.simulation.time_limit / s.simulation.physics_dt() + 2.0;
  const double bytes = steps * (160.0 + 56.0 * static_cast<double>(world.pedestrians().size()));
  trace.reserve(static_cast<std::size_t>(std::min(bytes, 256.0 * 1024 * 1024)));
  begin_trace(trace, s, planner, seed, path, world);
  append_step(trace, true, world, SpeedAction::kMaintain, {}, {}, nullptr);
}

void finish_trace(std::string& trace, const nlohmann::json& result) {
  trace += "\n],\"result\":" + result.dump() + "}\n";
}

void check_trace_format(const nlohmann::json& trace, const std::string& source) {
  if (!trace.is_object() || !trace.contains("format") || trace["format"] != kTraceFormat) {
    throw InputError(source + ": not a porca trace (expected \"format\": \"" + kTraceFormat + "\")");
  }
}

void TraceReader::fail(const std::string& where, const std::string& what) const {
  throw InputError(source_ + ": " + where + ": " + what);
}

const nlohmann::json& TraceReader::field(const nlohmann::json& j, const char* key, const std::string& where) const {
  if (!j.is_object() || !j.contains(key)) fail(where, std::string("missing field \"") + key + "\"");
  return j[key];
}

double TraceReader::number(const nlohmann::json& j, const std::string& where) const {
  if (!j.is_number()) fail(where, "expected a number, got " + std::string(j.type_name()));
  const double x = j.get<double>();
  if (!std::isfinite(x) || std::fabs(x) > kMaxTraceMagnitude) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    fail(where, std::string("value ") + text + " outside [-1e7, 1e7]");
  }
  return x;
}

const nlohmann::json& TraceReader::array(const nlohmann::json& j, const std::string& where, std::size_t min_size) const {
  if (!j.is_array()) fail(where, "expected an array, got " + std::string(j.type_name()));
  if (j.size() < min_size) fail(where, "expected at least " + std::to_string(min_size) + " entries");
  return j;
}

nlohmann::json TraceReader::point(const nlohmann::json& j, const std::string& where) const {
  array(j, where, 2);
  return nlohmann::json::array({rounded(number(j[0], where + "[0]"), 100), rounded(number(j[1], where + "[1]"), 100)});
}

nlohmann::json TraceReader::points(const nlohmann::json& j, const std::string& where) const {
  nlohmann::json out = nlohmann::json::array();
  std::size_t i = 0;
  for (const auto& p : array(j, where)) out.push_back(point(p, where + "[" + std::to_string(i++) + "]"));
  return out;
}

int TraceReader::integer(const nlohmann::json& j, const std::string& where) const {
  if (!j.is_number_integer()) fail(where, "expected an integer");
  const long long v = j.get<long long>();
  if (v < -1000000000LL || v > 1000000000LL) fail(where, "value " + std::to_string(v) + " outside [-1e9, 1e9]");
  return static_cast<int>(v);
}

}  // namespace porca::sim
