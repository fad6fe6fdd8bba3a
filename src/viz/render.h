// porca render: a trial trace (porca run --trace) drawn as one SVG: the map, obstacles, goals, the
// vehicle's path, its footprint at intervals coloured by speed, pedestrian trails coloured by
// (hidden) intention, and collisions.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace porca::viz {

struct RenderStyle {
  double interval = 1.0;  ///< s between drawn vehicle footprints, > 0.
  double scale = 20.0;    ///< Pixels per metre.
};

/// The SVG of `trace` (a parsed porca-trace/1), with an optional path file ({"points": ...})
/// drawn over it. A trace of the wrong shape is an InputError naming `source`.
std::string render_trace_svg(const nlohmann::json& trace, const RenderStyle& style,
                             const nlohmann::json* path_overlay, const std::string& source);

}  // namespace porca::viz
