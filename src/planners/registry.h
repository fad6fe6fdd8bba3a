// The planners by name, as the CLI and the benchmark spell them, with their parameters.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planners/planner_params.h"
#include "sim/field_table.h"
#include "sim/planner_interface.h"
#include "sim/scenario.h"

namespace porca::planners {
class ScenarioContext;
}

namespace porca::planners {

struct PlannerInfo {
  std::string name;
  std::string summary;
  std::vector<sim::FieldSpec> params;  ///< From the planner's table (planner_fields.h).
};

/// Every planner, in the paper's table order.
const std::vector<PlannerInfo>& planner_infos();
std::vector<std::string> planner_names();

/// Throws InputError for a parameter of an unknown planner or an unknown parameter name.
void validate_params(const PlannerParams& params);

/// A planner for one trial of `scenario`. Throws InputError for an unknown name (listing the
/// known ones) or a bad parameter value.
std::unique_ptr<sim::Planner> make_planner(const std::string& name, const ScenarioContext& context,
                                           const PlannerParams& params);

}  // namespace porca::planners
