// Recorded crowds as scenarios (`porca import`, docs/IMPORT.md): a clip of a data set with a
// vehicle becomes a scenario in which our vehicle starts where the recorded vehicle started,
// follows a path fitted to its recorded track and must reach its recorded end, among pedestrians
// who either replay their recorded tracks (they do not see our vehicle) or start from their
// recorded states and walk with a chosen model to their recorded end points. The other recorded
// vehicles replay their tracks (moving) or stand as obstacles (parked).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "data/trajectories.h"

namespace porca::data {

struct ImportConfig {
  std::string data;             ///< The pedestrian file (vci: *_traj_ped_filtered.csv).
  std::string format = "vci";   ///< vci | ethucy | obsmat (the last two carry no vehicles).
  std::optional<long long> vehicle;  ///< Recorded vehicle id; default: the one that travels farthest.
  std::optional<double> start;       ///< s from the clip's first frame; default: the vehicle's first.
  std::optional<double> duration;    ///< s; default: to the vehicle's last sample.
  std::string crowd = "replay";      ///< replay | reactive
  std::string model = "porca";       ///< Reactive crowds: porca | orca | social-force.
  std::string name;                  ///< Scenario name; default: derived from the file and window.
  VciSource vci;                     ///< vci: which recording (DUT or CITR) and its frame rate.
};

/// The scenario file's JSON, validated by the scenario reader. Throws InputError naming the file
/// and row or the flag, the value and what is allowed: no vehicle, a vehicle that never moves, a
/// window shorter than one planner period, malformed or non-finite rows.
nlohmann::json import_scenario(const ImportConfig& config);

}  // namespace porca::data
