// porca replay: one or two trial traces (porca run --trace) as one self-contained HTML page that
// plays them on one time line (canvas drawing, no network, no external scripts or fonts).
//
// The page (src/viz/replay_page.html, compiled in) draws the scene, the clearance plot, the
// collision list and, for the POMDP planners, each decision's bounds and beliefs; the controls and
// the address options (#t=, &intentions=, &play=, &speed=, &bench=) are documented in
// docs/REPLAY.md. The trial data is stored as integers (cm for pedestrians, mm for the vehicle
// and clearances, ms for time, positions as deltas), so a 150-pedestrian, 6-minute trial is a
// few MB.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace porca::viz {

struct ReplayTrace {
  nlohmann::json trace;  ///< A parsed porca-trace/1.
  std::string source;    ///< Its file, for error messages.
};

/// The page for `traces` (one or two). A trace of the wrong shape is an InputError naming its
/// source, the step and the field.
std::string replay_html(const std::vector<ReplayTrace>& traces);

}  // namespace porca::viz
