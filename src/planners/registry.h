// The planners by name: a plain list of the specs each planner declares in its own file
// (planner_spec.h), plus any a program adds at run time (a test build's toy planner, the Python
// module's planners). The CLI, the benchmark and the docs know planners only through this list.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planners/planner_params.h"
#include "planners/planner_spec.h"
#include "sim/planner_interface.h"

namespace porca::planners {

/// The planner that records the situations `porca planner-bench` replays: it drives the same
/// whatever the planner under test would do.
inline constexpr const char* kRecordingPlanner = "const-speed";
/// The paper's planner: what `porca planner-bench` times unless told otherwise.
inline constexpr const char* kPaperPlanner = "pomdp-porca";

/// Every planner: the built-in ones in the paper's table order, then those added.
const std::vector<const PlannerSpec*>& planner_specs();
std::vector<std::string> planner_names();
/// The paper's five (Table II's rows, in its order): what `porca bench` runs by default
/// (`--planners paper`); `all` is planner_names().
const std::vector<std::string>& paper_planner_names();
/// The planner called `name`; throws InputError listing the known ones.
const PlannerSpec& planner_spec(const std::string& name);

/// Adds a planner after the built-in ones (before any run; not thread-safe). Throws
/// std::invalid_argument for a name already taken. The spec must outlive every use.
void add_planner(const PlannerSpec& spec);

/// Throws InputError for a parameter of an unknown planner or an unknown parameter name.
void validate_params(const PlannerParams& params);

/// `name` configured for `context`'s scenario (parameters read once). Throws InputError.
ConfiguredPlanner configure_planner(const std::string& name, const ScenarioContext& context,
                                    const PlannerParams& params);

/// A planner for one trial of `scenario`. Throws InputError for an unknown name (listing the
/// known ones) or a bad parameter value.
std::unique_ptr<sim::Planner> make_planner(const std::string& name, const ScenarioContext& context,
                                           const PlannerParams& params);

}  // namespace porca::planners
