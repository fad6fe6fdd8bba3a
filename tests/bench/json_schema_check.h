// A small validator of the JSON Schema words scenario_schema() uses (type, properties, required,
// additionalProperties, items, minItems, maxItems, minimum, exclusiveMinimum, maximum, enum,
// const, oneOf): enough to check that the schema describes the files we write.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/scenario_fields.h"

namespace porca::testing {

/// Validates `v` against the subset of JSON Schema that scenario_schema() uses.
inline void validate(const nlohmann::json& v, const nlohmann::json& schema, const std::string& at, std::vector<std::string>& errors) {
  const auto fail = [&](const std::string& why) { errors.push_back(at + ": " + why); };
  if (schema.contains("oneOf")) {
    int matches = 0;
    for (const auto& option : schema["oneOf"]) {
      std::vector<std::string> e;
      validate(v, option, at, e);
      matches += e.empty();
    }
    if (matches != 1) fail("matches " + std::to_string(matches) + " of oneOf");
  }
  if (schema.contains("const") && v != schema["const"]) fail("not the constant");
  if (schema.contains("enum") && std::find(schema["enum"].begin(), schema["enum"].end(), v) == schema["enum"].end()) {
    fail("not in the enum");
  }
  if (schema.contains("type")) {
    const std::string t = schema["type"];
    const bool ok = (t == "object" && v.is_object()) || (t == "array" && v.is_array()) ||
                    (t == "number" && v.is_number()) || (t == "integer" && v.is_number_integer()) ||
                    (t == "boolean" && v.is_boolean()) || (t == "string" && v.is_string());
    if (!ok) return fail("not of type " + t);
  }
  if (v.is_number()) {
    const double x = v.get<double>();
    if (schema.contains("minimum") && x < schema["minimum"].get<double>()) fail("below the minimum");
    if (schema.contains("exclusiveMinimum") && x <= schema["exclusiveMinimum"].get<double>()) fail("not above the minimum");
    if (schema.contains("maximum") && x > schema["maximum"].get<double>()) fail("above the maximum");
  }
  if (v.is_array()) {
    if (schema.contains("minItems") && v.size() < schema["minItems"].get<std::size_t>()) fail("too few items");
    if (schema.contains("maxItems") && v.size() > schema["maxItems"].get<std::size_t>()) fail("too many items");
    if (schema.contains("items")) {
      for (std::size_t i = 0; i < v.size(); ++i) validate(v[i], schema["items"], at + "/" + std::to_string(i), errors);
    }
  }
  if (v.is_object()) {
    for (const auto& key : schema.value("required", nlohmann::json::array())) {
      if (!v.contains(key.get<std::string>())) fail("lacks " + key.get<std::string>());
    }
    for (const auto& [key, value] : v.items()) {
      if (schema.contains("properties") && schema["properties"].contains(key)) {
        validate(value, schema["properties"][key], at + "/" + key, errors);
      } else if (schema.value("additionalProperties", true) == false) {
        fail("unknown key " + key);
      }
    }
  }
}

inline std::vector<std::string> schema_errors(const nlohmann::json& scenario) {
  std::vector<std::string> errors;
  validate(scenario, sim::scenario_schema(), "", errors);
  return errors;
}

}  // namespace porca::testing
