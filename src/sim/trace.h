// The trace format, porca-trace/1 (docs/SCENARIOS.md, "trace"), in one place: the writer the
// trial loop calls (run_trial with TrialOptions::trace) and the reader that render, replay and the
// fuzz target read traces with. A trace holds everything needed to recompute the trial's contacts
// (pedestrian radii, the footprint, collision_speed, every step's speed and steering).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/path.h"
#include "sim/planner_interface.h"
#include "sim/scenario.h"

namespace porca::sim {

class World;

inline constexpr const char* kTraceFormat = "porca-trace/1";
/// Beyond this (m, m/s, s) a value is not one of ours: readers refuse it.
inline constexpr double kMaxTraceMagnitude = 1e7;

// Writing (the trial loop).
/// The header and the first step (the state before the first decision) into `trace`.
void start_trace(std::string& trace, const Scenario& s, const std::string& planner, std::uint64_t seed,
                 const Path& path, const World& world);
/// One physics step: the vehicle, the people present, new collisions and contacts, a new path,
/// the planner's decision_info() on the step a decision was made.
void append_step(std::string& out, bool first, const World& w, SpeedAction action, const std::vector<int>& hits,
                 const std::vector<int>& contacts, const Path* new_path, const nlohmann::json& decision = nullptr);
/// The end: the trial's record without timing (TrialResult::to_json(false)).
void finish_trace(std::string& trace, const nlohmann::json& result);

// Reading.
/// Throws InputError naming `source` unless `trace` is an object of format porca-trace/1.
void check_trace_format(const nlohmann::json& trace, const std::string& source);

/// Reads a trace's values with errors that name the file, the step and the field.
class TraceReader {
 public:
  explicit TraceReader(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(const std::string& where, const std::string& what) const;
  const nlohmann::json& field(const nlohmann::json& j, const char* key, const std::string& where) const;
  /// A finite number within +-kMaxTraceMagnitude.
  double number(const nlohmann::json& j, const std::string& where) const;
  const nlohmann::json& array(const nlohmann::json& j, const std::string& where, std::size_t min_size = 0) const;
  /// [x, y], rounded to cm.
  nlohmann::json point(const nlohmann::json& j, const std::string& where) const;
  nlohmann::json points(const nlohmann::json& j, const std::string& where) const;
  /// An integer within +-1e9.
  int integer(const nlohmann::json& j, const std::string& where) const;
  static double rounded(double x, double per_unit) { return std::round(x * per_unit) / per_unit; }
  static long long quantized(double x, double per_unit) { return std::llround(x * per_unit); }

 private:
  std::string source_;
};

}  // namespace porca::sim
