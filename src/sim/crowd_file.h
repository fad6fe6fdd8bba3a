// The files of `porca crowd`: an agents CSV, an obstacles JSON, and the trajectory CSV it writes.
//
// agents CSV: header with the columns id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed in
// any order, optionally pvx,pvy (a fixed preferred velocity for every step). Units m, m/s.
// obstacles JSON: {"obstacles": [[[x,y], [x,y], [x,y], ...], ...]}, polygons counter-clockwise.
// trajectory CSV: step,id,x,y,vx,vy; step 0 is the input state.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/output_file.h"
#include "models/agent.h"
#include "models/obstacle_set.h"

namespace porca {

struct CrowdAgentSpec {
  long long id = 0;
  models::Agent agent;
  models::Vec2 goal = models::Vec2::Zero();
  double pref_speed = 0.0;
  std::optional<models::Vec2> fixed_pref_velocity;  ///< From pvx,pvy when present.
};

/// Reads and validates an agents CSV; throws InputError naming file, line and field.
std::vector<CrowdAgentSpec> read_agents_csv(const std::string& path);

/// Validates polygons (>= 3 vertices, finite, counter-clockwise with positive area); `where`
/// names the file and the JSON path for messages. Throws InputError.
void validate_polygon(const models::Polygon& polygon, const std::string& where);

/// Reads {"obstacles": [...]} and validates every polygon. Throws InputError.
std::vector<models::Polygon> read_obstacles_json(const std::string& path);

// Writing outputs: core/output_file.h (write_file_atomically, prepare_output_file).

}  // namespace porca
