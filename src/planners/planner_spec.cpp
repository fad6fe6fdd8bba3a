#include "planners/planner_spec.h"

#include <limits>

#include "sim/scenario_fields.h"
#include "core/text_format.h"

namespace porca::planners {

namespace {

/// The JSON a field of `kind` reads for `text`; the text itself (a string) when it is not one.
nlohmann::json param_json(const core::FieldSpec& spec, const std::string& text) {
  switch (spec.kind) {
    case core::FieldKind::kInteger:
      if (const auto x = parse_integer(text)) return *x;
      if (const auto x = parse_double(text)) return *x;  // 3.0 is the integer 3; 3.5 is refused
      return text;
    case core::FieldKind::kNumber:
      if (text == "inf") return std::numeric_limits<double>::infinity();
      if (const auto x = parse_double(text)) return *x;
      return text;
    case core::FieldKind::kFlag:
      if (text == "true") return true;
      if (text == "false") return false;
      return text;
    case core::FieldKind::kChoice:
    case core::FieldKind::kText:
    case core::FieldKind::kValue:
      return text;
  }
  return text;
}

}  // namespace

core::Resolve resolver(const sim::Scenario& scenario) {
  return [&scenario](const std::string& field) { return sim::scenario_value(scenario, field); };
}

JsonValue param_object(const std::vector<core::FieldSpec>& fields, const std::string& planner,
                            const PlannerParams& params, nlohmann::json& storage) {
  storage = nlohmann::json::object();
  std::map<std::string, std::string> texts;
  const std::string prefix = planner + ".";
  for (const auto& [key, text] : params.values()) {
    if (key.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string name = key.substr(prefix.size());
    texts[name] = text;
    const core::FieldSpec* spec = nullptr;
    for (const auto& f : fields) {
      if (f.name == name) spec = &f;
    }
    storage[name] = spec ? param_json(*spec, text) : nlohmann::json(text);
  }
  return JsonValue::flags(storage, "--param " + prefix, std::move(texts));
}

}  // namespace porca::planners
