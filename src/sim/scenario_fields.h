// The fields of a scenario file, one table per object (field_table.h): what parse_scenario reads,
// what `porca schema` prints and what docs/SCENARIOS.md's tables show.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/field_table.h"
#include "sim/scenario.h"

namespace porca::sim {

/// The top level; its readers read the nested objects with the tables below. `read` fills a
/// Scenario whose `file` and `name` are set (the name is the fallback for a file without one).
const core::FieldTable<Scenario>& scenario_fields();

/// The nested objects' tables, by the JSON path docs use for them ("vehicle", "crowd.params",
/// "crowd.pedestrians[]", ...), in the order of the file format.
std::vector<std::pair<std::string, std::vector<core::FieldSpec>>> scenario_field_specs();

/// A numeric field of a read scenario by its dotted name ("vehicle.max_speed", "simulation.planner_period"):
/// what planner tables' bounds and defaults name. Throws std::logic_error for an unknown name.
double scenario_value(const Scenario& scenario, const std::string& field);

/// The JSON schema (draft 2020-12) of a scenario file, from the tables.
nlohmann::json scenario_schema();

}  // namespace porca::sim
