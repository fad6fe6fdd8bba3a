// Table II from trial results: one row per (scenario, planner), the paper's metrics over
// successful trials with 95% intervals (docs/METRICS.md), and its JSON and CSV forms.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/metric_spec.h"
#include "sim/trial.h"

namespace porca::bench {

/// Rows in the order (scenario, planner) first appear in `order`; trials of one row in any order.
/// Each row: scenario, planner, trials, successes and every metric of sim::metric_specs().
nlohmann::json summarize(const std::vector<sim::TrialResult>& results,
                         const std::vector<std::pair<std::string, std::string>>& order);

/// The same rows, flat: one CSV line per row (RFC 4180 quoting). `axes`: leading columns read from
/// each row's "axes" object (a sweep's values).
std::string summary_csv(const nlohmann::json& summary, const std::vector<std::string>& axes = {});

/// A metric's value in a row by its name ("planning_ms.max" inside "planning_ms"); null if absent.
const nlohmann::json& metric_value(const nlohmann::json& row, const std::string& name);

/// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text);

}  // namespace porca::bench
