// SVG charts of benchmark results (`porca plot`, and the plots a sweep writes): no dependency,
// one self-contained file per metric.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace porca::viz {

/// One bar chart per Table II metric (a bar per scenario and planner, with its 95% interval), in
/// out_dir/METRIC.svg. `source` names the summary in error messages; a summary that is not
/// summary.json's shape is an InputError naming the field. Without `force`, an SVG that exists
/// already is an InputError before any is written.
void plot_summary(const nlohmann::json& summary, const std::string& out_dir, const std::string& source,
                  bool force = false);

/// For a sweep: one line chart per metric against the first axis' values (numeric axes to scale,
/// others evenly spaced), a line per planner and combination of the other axes' values, with 95%
/// intervals, in out_dir. Without `force`, an SVG that exists already is an InputError first.
void plot_sweep(const nlohmann::json& sweep, const std::string& out_dir, bool force = true);

}  // namespace porca::viz
