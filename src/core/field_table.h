// Parameters defined once. Every field of a scenario file and every planner parameter is one
// declarative entry: its name, unit, range, default, the member it sets and one line of meaning.
// Reading and validating scenario files (FieldTable::read), reading `--param` values
// (planners/planner_spec.h), `porca list`, the JSON schema of scenario files (`porca schema`) and
// the field tables in docs/ (`porca docs`) are all produced from these entries, so a range or a
// default is written in one place and the docs cannot drift (a test compares them).
//
// Rules every table follows (docs/DESIGN.md, "Parameters"):
//  - Fields are read in table order; a range end may name a field read before it in the same
//    object (`wheelbase` is at most `length`) or, for planners, a scenario field
//    (`vehicle.max_speed`).
//  - An absent field takes its default, clamped into its range (`wheelbase` of a 0.8 m vehicle is
//    0.8 m). The defaults are the table's defaults object: the struct's own initialisers for
//    scenario parts, the planner's configuration for planners.
//  - Structured values (points, boxes, nested objects, arrays) have a reader of their own, given
//    the enclosing object; the table still names them, so the docs and the schema list them and
//    an unknown key stays an error.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/input_error.h"
#include "core/json_reader.h"

namespace porca::core {

/// One end of a range: a number, or the value of another field (by name) when it is read.
struct Bound {
  Bound(double v) : value(v) {}  // NOLINT: a number is a bound
  Bound(const char* f) : field(f) {}  // NOLINT: so is a field's name
  double value = 0.0;
  std::string field;  ///< Empty: `value`.
};

struct Range {
  Bound lo = -std::numeric_limits<double>::infinity();
  Bound hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  ///< (lo, hi] instead of [lo, hi].
};
/// [lo, hi].
inline Range in(Bound lo, Bound hi) { return {std::move(lo), std::move(hi), false}; }
/// (lo, hi].
inline Range above(Bound lo, Bound hi) { return {std::move(lo), std::move(hi), true}; }

enum class FieldKind {
  kNumber,   ///< A real number in a range.
  kInteger,  ///< An integer in a range.
  kChoice,   ///< One word of a list.
  kFlag,     ///< true or false.
  kText,     ///< Free text.
  kValue,    ///< A structured value with its own reader.
};

/// What a field is, without the member it sets: what docs, help and schema are made of.
struct FieldSpec {
  std::string name;
  FieldKind kind = FieldKind::kNumber;
  std::string unit;                  ///< "m", "s", "m/s", ...; empty when dimensionless.
  Range range;                       ///< kNumber, kInteger.
  std::vector<std::string> choices;  ///< kChoice.
  bool infinity = false;             ///< kNumber: "inf" is allowed too (flags only: JSON has no inf).
  bool required = false;
  std::string default_from;          ///< The default is this field's value (`vehicle.default_speed`).
  std::string default_text;          ///< The default as docs show it (filled by the table).
  std::string type;                  ///< kValue: how it is written, e.g. "[x, y]".
  nlohmann::json schema;             ///< kValue: its JSON schema.
  std::string meaning;

  /// "(0, 20]", "[0, max_speed]", "porca | orca", "true | false", or the kValue's type.
  std::string range_text() const;
  /// The JSON schema of the field (the range as minimum/maximum where it is a number).
  nlohmann::json json_schema() const;
};

/// A number in [lo, hi] (or (lo, hi]) from JSON, with JsonValue's messages; with `infinity`,
/// +inf too (a flag's "inf": JSON files cannot write it).
double read_number(const JsonValue& v, double lo, double hi, bool lo_open, bool infinity = false);
/// The default as docs show it: "1.54", "inf", "30", "true", "porca", "= vehicle.default_speed".
std::string default_text(const FieldSpec& spec, double number, const std::string& text);

/// "[lo, hi]" or "(lo, hi]" with numbers as messages write them (integers without a fraction).
std::string interval_text(double lo, double hi, bool lo_open, bool integer);
/// "a | b | c".
std::string choices_text(const std::vector<std::string>& choices);

/// Looks up a field outside the table a bound or default names (a scenario field for planners).
using Resolve = std::function<double(const std::string& field)>;

/// A field of T: its spec and how it reads and writes T.
template <class T>
struct Field {
  FieldSpec spec;
  std::function<double(const T&)> get;                  ///< kNumber, kInteger, kFlag.
  std::function<void(T&, double)> set;
  std::function<std::string(const T&)> get_text;        ///< kChoice, kText.
  std::function<void(T&, const std::string&)> set_text;
  std::function<void(JsonValue& object, T&)> read;      ///< kValue: finds its own key in `object`.
  /// Read only when this holds for what was read before (a replayed person has no "position").
  std::function<bool(const T&)> applies;
  /// A check of what was read so far, run right after this field (a rule between fields).
  std::function<void(JsonValue& object, const T&)> check;
  /// Fields of the same table this one's reading depends on (InputErrorCollector: skipped when
  /// one of them failed).
  std::vector<std::string> needs;

  Field needing(std::vector<std::string> fields) && {
    needs = std::move(fields);
    return std::move(*this);
  }

  Field required() && {
    spec.required = true;
    return std::move(*this);
  }
  Field infinity_allowed() && {
    spec.infinity = true;
    return std::move(*this);
  }
  Field default_from(std::string field) && {
    spec.default_from = std::move(field);
    return std::move(*this);
  }
  Field only_if(std::function<bool(const T&)> predicate) && {
    applies = std::move(predicate);
    return std::move(*this);
  }
  Field then(std::function<void(JsonValue& object, const T&)> rule) && {
    check = std::move(rule);
    return std::move(*this);
  }
  /// What docs show as the default when the defaults object cannot say ("the file stem").
  Field shown(std::string default_text) && {
    spec.default_text = std::move(default_text);
    return std::move(*this);
  }
};

/// The entries of one object (a scenario part, a planner) with the object that holds their defaults.
template <class T>
class FieldTable {
 public:
  FieldTable(T defaults, std::vector<Field<T>> fields) : defaults_(std::move(defaults)), fields_(std::move(fields)) {
    for (auto& f : fields_) f.spec.default_text = describe_default(f);
  }

  const T& defaults() const { return defaults_; }
  const std::vector<Field<T>>& fields() const { return fields_; }
  std::vector<FieldSpec> specs() const {
    std::vector<FieldSpec> out;
    for (const auto& f : fields_) out.push_back(f.spec);
    return out;
  }

  /// The value of a bound for `t` as read so far.
  double bound(const Bound& b, const T& t, const Resolve& outer) const {
    if (b.field.empty()) return b.value;
    for (const auto& f : fields_) {
      if (f.spec.name == b.field && f.get) return f.get(t);
    }
    if (!outer) throw std::logic_error("field table: '" + b.field + "' names no field here");
    return outer(b.field);
  }

  /// Reads the object's fields into `out` (which holds the defaults, or what was read before),
  /// in table order, and rejects unknown keys. Throws InputError naming file, path, value and range.
  /// `outer` resolves the fields outside the table that bounds and defaults name (a planner's
  /// `vehicle.max_speed`). The one reader of scenario parts and of `--param` values alike.
  void read(JsonValue& object, T& out, const Resolve& outer = {}) const {
    read_fields(object, out, outer);
    if (InputErrorCollector* errors = InputErrorCollector::active()) {
      try {
        object.finish();
      } catch (const InputError& e) {
        errors->add(e.what());
      }
      return;
    }
    object.finish();
  }
  /// The same without refusing the keys it does not know: for an object several tables share
  /// (crowd.params: each model reads its own keys; the caller finishes the object).
  void read_fields(JsonValue& object, T& out, const Resolve& outer = {}) const {
    InputErrorCollector* errors = InputErrorCollector::active();
    std::vector<std::string> failed;  // with a collector: fields that failed or were skipped
    for (const auto& f : fields_) {
      if (f.applies && !f.applies(out)) continue;
      if (!errors) {
        read_field(object, f, out, outer);
        if (f.check) f.check(object, out);
        continue;
      }
      const bool blocked = std::any_of(f.needs.begin(), f.needs.end(), [&](const std::string& n) {
        return std::find(failed.begin(), failed.end(), n) != failed.end();
      });
      const std::size_t before = errors->errors().size();
      if (blocked) {
        (void)object.find(f.spec.name);  // its key is not unknown, only not read
      } else {
        try {
          read_field(object, f, out, outer);
          if (f.check) f.check(object, out);
        } catch (const InputError& e) {
          errors->add(e.what());
        }
      }
      // Failed here or inside (a nested table notes its own errors and returns).
      if (blocked || errors->errors().size() > before) failed.push_back(f.spec.name);
    }
  }

  /// The value an absent field takes: its default (or `default_from`), clamped into its range.
  double default_value(const Field<T>& f, const T& t, const Resolve& outer) const {
    const double x = f.spec.default_from.empty() ? f.get(t) : bound(f.spec.default_from.c_str(), t, outer);
    if (f.spec.infinity && std::isinf(x)) return x;  // "inf" is allowed beside the range
    const double lo = bound(f.spec.range.lo, t, outer);
    const double hi = bound(f.spec.range.hi, t, outer);
    return std::clamp(x, lo, std::max(lo, hi));
  }

 private:
  void read_field(JsonValue& object, const Field<T>& f, T& out, const Resolve& outer) const {
    const FieldSpec& s = f.spec;
    if (s.kind == FieldKind::kValue) {
      f.read(object, out);
      return;
    }
    std::optional<JsonValue> v = s.required ? std::optional<JsonValue>(object.at(s.name)) : object.find(s.name);
    switch (s.kind) {
      case FieldKind::kNumber:
      case FieldKind::kInteger: {
        if (!v) {
          f.set(out, default_value(f, out, outer));
          return;
        }
        const double lo = bound(s.range.lo, out, outer);
        const double hi = bound(s.range.hi, out, outer);
        if (s.kind == FieldKind::kInteger) {
          f.set(out, static_cast<double>(v->integer(static_cast<long long>(lo), static_cast<long long>(hi))));
        } else {
          f.set(out, read_number(*v, lo, hi, s.range.lo_open, s.infinity));
        }
        return;
      }
      case FieldKind::kChoice:
        if (v) f.set_text(out, v->one_of(s.choices));
        return;
      case FieldKind::kText:
        if (v) f.set_text(out, v->string());
        return;
      case FieldKind::kFlag:
        if (v) f.set(out, v->boolean() ? 1.0 : 0.0);
        return;
      case FieldKind::kValue:
        return;
    }
  }

  std::string describe_default(const Field<T>& f) const;

  T defaults_;
  std::vector<Field<T>> fields_;
};


template <class T>
std::string FieldTable<T>::describe_default(const Field<T>& f) const {
  if (!f.spec.default_text.empty()) return f.spec.default_text;  // given by hand (kValue)
  if (f.spec.required) return "required";
  if (f.spec.kind == FieldKind::kValue) return "";
  const bool textual = f.spec.kind == FieldKind::kChoice || f.spec.kind == FieldKind::kText;
  return default_text(f.spec, textual || !f.get ? 0.0 : f.get(defaults_),
                      textual && f.get_text ? f.get_text(defaults_) : std::string());
}

/// Builders of entries for a table of T. `ref` is a member pointer (`&VehicleSpec::length`) or a
/// lambda returning a reference (`[](auto& p) -> auto& { return p.orca.time_horizon; }`).
template <class T>
struct Fields {
  template <class Ref>
  static Field<T> number(std::string name, std::string unit, Range range, Ref ref, std::string meaning) {
    Field<T> f = named(std::move(name), FieldKind::kNumber, std::move(meaning));
    f.spec.unit = std::move(unit);
    f.spec.range = std::move(range);
    f.get = [ref](const T& t) { return static_cast<double>(std::invoke(ref, t)); };
    f.set = [ref](T& t, double x) {
      auto& member = std::invoke(ref, t);
      member = static_cast<std::remove_reference_t<decltype(member)>>(x);
    };
    return f;
  }
  template <class Ref>
  static Field<T> integer(std::string name, Range range, Ref ref, std::string meaning) {
    Field<T> f = number(std::move(name), "", std::move(range), ref, std::move(meaning));
    f.spec.kind = FieldKind::kInteger;
    return f;
  }
  template <class Ref>
  static Field<T> flag(std::string name, Ref ref, std::string meaning) {
    Field<T> f = named(std::move(name), FieldKind::kFlag, std::move(meaning));
    f.get = [ref](const T& t) { return std::invoke(ref, t) ? 1.0 : 0.0; };
    f.set = [ref](T& t, double x) { std::invoke(ref, t) = x != 0.0; };
    return f;
  }
  template <class Ref>
  static Field<T> text(std::string name, Ref ref, std::string meaning) {
    Field<T> f = choice(std::move(name), {}, ref, std::move(meaning));
    f.spec.kind = FieldKind::kText;
    return f;
  }
  /// A choice stored as its word.
  template <class Ref>
  static Field<T> choice(std::string name, std::vector<std::string> choices, Ref ref, std::string meaning) {
    return choice(std::move(name), std::move(choices),
                  [ref](const T& t) { return std::string(std::invoke(ref, t)); },
                  [ref](T& t, const std::string& x) { std::invoke(ref, t) = x; }, std::move(meaning));
  }
  /// A choice stored otherwise (an enum): `get` gives the word, `set` takes it.
  static Field<T> choice(std::string name, std::vector<std::string> choices,
                         std::function<std::string(const T&)> get, std::function<void(T&, const std::string&)> set,
                         std::string meaning) {
    Field<T> f = named(std::move(name), FieldKind::kChoice, std::move(meaning));
    f.spec.choices = std::move(choices);
    f.get_text = std::move(get);
    f.set_text = std::move(set);
    return f;
  }
  /// A structured value: `type` says how it is written, `schema` is its JSON schema, `shown_default`
  /// what docs show when it is absent ("required" when `required`).
  static Field<T> value(std::string name, std::string type, nlohmann::json schema, std::string shown_default,
                        std::function<void(JsonValue&, T&)> read, std::string meaning) {
    Field<T> f = named(std::move(name), FieldKind::kValue, std::move(meaning));
    f.spec.type = std::move(type);
    f.spec.schema = std::move(schema);
    f.spec.default_text = std::move(shown_default);
    f.spec.required = f.spec.default_text == "required";
    f.read = std::move(read);
    return f;
  }

 private:
  static Field<T> named(std::string name, FieldKind kind, std::string meaning) {
    Field<T> f;
    f.spec.name = std::move(name);
    f.spec.kind = kind;
    f.spec.meaning = std::move(meaning);
    return f;
  }
};

/// The JSON schema of an object made of these fields (closed: unknown keys are not allowed).
nlohmann::json object_schema(const std::vector<FieldSpec>& fields, const std::string& description = "");
/// One line: "m, (0, 50]; default 2: meaning" (`porca list`, `--param` help).
std::string describe_field(const FieldSpec& spec);
/// A Markdown table of the fields: key, unit, range, default, meaning.
std::string markdown_table(const std::vector<FieldSpec>& fields);

}  // namespace porca::core
