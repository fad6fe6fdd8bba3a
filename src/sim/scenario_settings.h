// Fields of a scenario file set from the command line (`porca bench --set`, `porca sweep --set`):
// FIELD=VALUE with FIELD a dotted path into the file's JSON (`crowd.generators.0.count`) and
// VALUE a JSON value (`40`, `true`, `[1.0, 1.4]`) or, when it is not JSON, a string. The file is
// then validated as if it had been written that way, so a bad value gets the file's own error,
// naming the field and the allowed range.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/scenario.h"

namespace porca::sim {

struct ScenarioSetting {
  std::string field;  ///< Dotted path, as given.
  nlohmann::json value;
  std::string text() const;  ///< FIELD=VALUE, VALUE as compact JSON.
};

/// Parses FIELD=VALUE; throws InputError naming `flag` for a malformed item.
ScenarioSetting parse_setting(const std::string& item, const std::string& flag);
/// parse_setting() of each item, in order.
std::vector<ScenarioSetting> parse_settings(const std::vector<std::string>& items, const std::string& flag);

/// Splits a list of values at top-level commas (commas inside [...], {...} or "..." stay).
std::vector<std::string> split_values(const std::string& list);

/// Applies the settings to a file's JSON. Objects along the path must exist (a new key may be
/// added to an existing object; the scenario's own validation rejects unknown ones), and an
/// array index must be in range; otherwise InputError naming the setting and the file.
void apply_settings(nlohmann::json& scenario_json, const std::vector<ScenarioSetting>& settings,
                    const std::string& file);

/// load_scenario() with settings applied before validation. Messages name the file and the
/// settings.
ScenarioPtr load_scenario(const std::string& path, const std::vector<ScenarioSetting>& settings);

}  // namespace porca::sim
