// CI's regression check (`porca check-regression SUMMARY THRESHOLDS`): a benchmark summary
// against committed per-row bounds on the success and collision rates.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace porca::bench {

struct RegressionResult {
  int checked = 0;                    ///< Threshold rows compared.
  int absent = 0;                     ///< Threshold rows the summary has not (only_present).
  std::vector<std::string> failures;  ///< One line per bound broken (or row missing).
};

/// Thresholds: {"rows": [{"scenario", "planner", "min_success_rate"?, "max_success_rate"?,
/// "max_collision_rate"?}], ...}; at least one row, each with at least one bound in [0, 1], no
/// other keys in a row. A malformed summary or thresholds file is an InputError naming the file
/// and the field; broken bounds are failures (porca exits 3 for them). A threshold row the
/// summary lacks is a failure too, unless `only_present` (a run of a subset: the absent rows are
/// counted, and a summary that matches no row at all is an InputError, never a silent pass).
RegressionResult check_regression(const nlohmann::json& summary, const std::string& summary_name,
                                  const nlohmann::json& thresholds, const std::string& thresholds_name,
                                  bool only_present = false);

}  // namespace porca::bench
