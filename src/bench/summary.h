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

/// The same rows, flat: one CSV line per row (RFC 4180 quoting). `axes`: leading columns read from
/// each row's "axes" object (a sweep's values).
std::string summary_csv(const nlohmann::json& summary, const std::vector<std::string>& axes = {});

/// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text);

}  // namespace porca::bench
