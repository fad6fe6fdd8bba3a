// Helpers for world tests: small scenarios from JSON text and scripted planners.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sim/planner_interface.h"
#include "sim/scenario.h"

namespace porca::testing {

/// A straight 16 m corridor scenario with `crowd` as its "crowd" object; no control noise.
inline nlohmann::json corridor_json(const nlohmann::json& crowd) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "world": {"bounds": [[-4, -8], [21, 8]]},
    "goals": [[-3, 0], [20, 5]],
    "vehicle": {"start": {"position": [0, 0], "heading": 0}, "goal": [16, 0],
                "max_speed": 1.0, "acceleration": 1.0, "control_noise": 0.0},
    "path": {"waypoints": [[0, 0], [16, 0]]},
    "simulation": {"substeps": 1}
  })");
  j["crowd"] = crowd;
  return j;
}

inline sim::Scenario scenario_from(const nlohmann::json& j, const std::string& name = "test") {
  return sim::parse_scenario(j, name + ".json", name);
}

/// Always the same action.
class FixedAction final : public sim::Planner {
 public:
  explicit FixedAction(sim::SpeedAction a) : action_(a) {}
  std::string_view name() const override { return "fixed-action"; }
  sim::Command decide(const sim::Observation&, Rng&) override {
    sim::Command c;
    c.action = action_;
    return c;
  }

 private:
  sim::SpeedAction action_;
};

/// A fixed speed.
class FixedSpeed final : public sim::Planner {
 public:
  explicit FixedSpeed(double v) : v_(v) {}
  std::string_view name() const override { return "fixed-speed"; }
  sim::Command decide(const sim::Observation&, Rng&) override {
    sim::Command c;
    c.target_speed = v_;
    return c;
  }

 private:
  double v_;
};

}  // namespace porca::testing
