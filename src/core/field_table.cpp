#include "core/field_table.h"

#include <cmath>
#include <limits>

#include "core/text_format.h"

namespace porca::core {

namespace {

std::string bound_text(const Bound& b, bool integer) {
  if (!b.field.empty()) return b.field;
  if (integer && std::isfinite(b.value)) return std::to_string(static_cast<long long>(b.value));
  return std::isinf(b.value) ? (b.value > 0 ? "inf" : "-inf") : format_double(b.value);
}

/// A table cell: pipes would end the cell.
std::string cell(std::string text) {
  for (std::size_t i = text.find('|'); i != std::string::npos; i = text.find('|', i + 2)) text.replace(i, 1, "\\|");
  return text;
}

}  // namespace

std::string interval_text(double lo, double hi, bool lo_open, bool integer) {
  return std::string(lo_open ? "(" : "[") + bound_text(lo, integer) + ", " + bound_text(hi, integer) + "]";
}

std::string choices_text(const std::vector<std::string>& choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "" : " | ") + c;
  return out;
}

double read_number(const JsonValue& v, double lo, double hi, bool lo_open, bool infinity) {
  if (infinity) {
    const std::string allowed = "a number in " + interval_text(lo, hi, lo_open, false) + " or inf";
    if (!v.raw().is_number()) v.fail(allowed);
    const double x = v.raw().get<double>();
    if (x == std::numeric_limits<double>::infinity()) return x;
    if (!std::isfinite(x) || x < lo || x > hi || (lo_open && x <= lo)) v.fail(allowed);
    return x;
  }
  if (!lo_open) return v.number(lo, hi);
  if (lo == 0.0) return v.positive_number(hi);
  const std::string allowed = "a number in (" + format_double(lo) + ", " + format_double(hi) + "]";
  if (!v.raw().is_number()) v.fail(allowed);
  const double x = v.raw().get<double>();
  if (!std::isfinite(x) || x <= lo || x > hi) v.fail(allowed);
  return x;
}

std::string default_text(const FieldSpec& spec, double number, const std::string& text) {
  if (!spec.default_from.empty()) return "= " + spec.default_from;
  switch (spec.kind) {
    case FieldKind::kNumber:
      return std::isinf(number) ? (number > 0 ? "inf" : "-inf") : format_double(number);
    case FieldKind::kInteger:
      return std::to_string(static_cast<long long>(number));
    case FieldKind::kFlag:
      return number != 0.0 ? "true" : "false";
    case FieldKind::kChoice:
      return text;
    case FieldKind::kText:
      return text.empty() ? "\"\"" : text;
    case FieldKind::kValue:
      return "";
  }
  return "";
}

std::string FieldSpec::range_text() const {
  switch (kind) {
    case FieldKind::kNumber:
    case FieldKind::kInteger: {
      const bool integer = kind == FieldKind::kInteger;
      std::string out = std::string(range.lo_open ? "(" : "[") + bound_text(range.lo, integer) + ", " +
                        bound_text(range.hi, integer) + "]";
      if (infinity) out += " or inf";
      return out;
    }
    case FieldKind::kChoice:
      return choices_text(choices);
    case FieldKind::kFlag:
      return "true | false";
    case FieldKind::kText:
      return "text";
    case FieldKind::kValue:
      return type;
  }
  return "";
}

nlohmann::json FieldSpec::json_schema() const {
  nlohmann::json s;
  switch (kind) {
    case FieldKind::kNumber:
    case FieldKind::kInteger:
      s["type"] = kind == FieldKind::kInteger ? "integer" : "number";
      if (range.lo.field.empty() && std::isfinite(range.lo.value)) {
        s[range.lo_open ? "exclusiveMinimum" : "minimum"] = range.lo.value;
      }
      if (range.hi.field.empty() && std::isfinite(range.hi.value)) s["maximum"] = range.hi.value;
      break;
    case FieldKind::kChoice:
      s["enum"] = choices;
      break;
    case FieldKind::kFlag:
      s["type"] = "boolean";
      break;
    case FieldKind::kText:
      s["type"] = "string";
      break;
    case FieldKind::kValue:
      s = schema;
      break;
  }
  std::string description = meaning;
  if (!unit.empty()) description = unit + (description.empty() ? "" : ": " + description);
  if (!range.lo.field.empty() || !range.hi.field.empty()) description += " (range " + range_text() + ")";
  if (!default_text.empty() && !required) description += " (default " + default_text + ")";
  if (!description.empty()) s["description"] = description;
  return s;
}

nlohmann::json object_schema(const std::vector<FieldSpec>& fields, const std::string& description) {
  nlohmann::json s;
  s["type"] = "object";
  if (!description.empty()) s["description"] = description;
  s["additionalProperties"] = false;
  nlohmann::json required = nlohmann::json::array();
  nlohmann::json properties = nlohmann::json::object();
  for (const auto& f : fields) {
    properties[f.name] = f.json_schema();
    if (f.required) required.push_back(f.name);
  }
  s["properties"] = properties;
  if (!required.empty()) s["required"] = required;
  return s;
}

std::string describe_field(const FieldSpec& f) {
  std::string out = f.unit.empty() ? f.range_text() : f.unit + ", " + f.range_text();
  if (!f.default_text.empty()) out += "; default " + f.default_text;
  if (!f.meaning.empty()) out += ": " + f.meaning;
  return out;
}

std::string markdown_table(const std::vector<FieldSpec>& fields) {
  std::string out = "| key | unit | range | default | meaning |\n|---|---|---|---|---|\n";
  for (const auto& f : fields) {
    out += "| `" + f.name + "` | " + cell(f.unit) + " | " + cell(f.range_text()) + " | " + cell(f.default_text) +
           " | " + cell(f.meaning) + " |\n";
  }
  return out;
}

}  // namespace porca::core
