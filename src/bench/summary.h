// Table II from trial results: one row per (scenario, planner), the paper's metrics over
// successful trials with 95% intervals (docs/METRICS.md), and its JSON and CSV forms.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/trial.h"

namespace porca::bench {

/// Rows in the order (scenario, planner) first appear in `order`; trials of one row in any order.
nlohmann::json summarize(const std::vector<sim::TrialResult>& results,
                         const std::vector<std::pair<std::string, std::string>>& order);

/// The same rows, flat: one CSV line per row.
std::string summary_csv(const nlohmann::json& summary);

}  // namespace porca::bench
