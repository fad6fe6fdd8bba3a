// Planners a merge meets that this program does not know: a run's shards may come from another
// program that added planners of its own (the Python module's, a C++ program's add_planner). A
// merge needs no planner for trials the shards hold, only its name and parameter names, so such a
// planner enters the registry as a stand-in that refuses to decide (a trial the shards lack
// cannot be run here, and the message says where it can).
#pragma once

#include <string>
#include <vector>

namespace porca::bench {

/// Adds a stand-in for each of `planners` the registry lacks, with the parameter names `params`
/// ("PLANNER.KEY=VALUE") give it. Not thread-safe: before the plan is built.
void enter_absent_planners(const std::vector<std::string>& planners, const std::vector<std::string>& params);

}  // namespace porca::bench
