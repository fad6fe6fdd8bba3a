// Strict reading of our JSON files: every value is checked for type and range, every object for
// unknown keys, and every error names the file, the JSON path (RFC 6901, e.g.
// /crowd/generators/0/count), the value and what is allowed. Errors are porca::InputError.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

namespace porca {

/// m: the largest coordinate a point may have. The world is single precision inside Box2D, whose
/// resolution at 10 km is already 1 mm; beyond, positions (and its assertions) fall apart.
inline constexpr double kMaxCoordinate = 1e4;

/// Deeper nesting than this is rejected while parsing.
inline constexpr int kMaxJsonDepth = 64;

/// Parses a whole JSON file; a syntax error names the file, line and column; nesting deeper than
/// kMaxJsonDepth and numbers beyond double range are InputErrors too.
nlohmann::json read_json_file(const std::string& path);
/// The same for text already read (`name` names it in messages).
nlohmann::json parse_json_text(const std::string& text, const std::string& name);

/// A view of one JSON value at a path. Objects remember which keys were read; finish() rejects
/// the rest (typos are errors, not silently ignored).
class JsonValue {
 public:
  JsonValue(const nlohmann::json& value, std::string file, std::string path);
  /// Flag values as one object (`--param reactive.d_near=5` as {"d_near": 5}), so that they go
  /// through the same table reader as files; messages name the flag as it was given
  /// (`prefix` + key + "=" + its text: "--param reactive.d_near=5: expected ...").
  static JsonValue flags(const nlohmann::json& object, std::string prefix, std::map<std::string, std::string> texts);

  const std::string& path() const { return path_; }
  const nlohmann::json& raw() const { return *value_; }
  [[noreturn]] void fail(const std::string& what_is_allowed) const;

  bool is_object() const { return value_->is_object(); }
  bool is_array() const { return value_->is_array(); }
  bool is_string() const { return value_->is_string(); }

  // Object access.
  bool has(const std::string& key) const;
  JsonValue at(const std::string& key);  ///< Required key.
  std::optional<JsonValue> find(const std::string& key);
  void finish() const;  ///< Throws on keys that were never read.

  // Arrays.
  std::size_t size() const;  ///< Requires an array.
  JsonValue operator[](std::size_t i) const;

  // Scalars.
  double number(double lo = -std::numeric_limits<double>::infinity(),
                double hi = std::numeric_limits<double>::infinity()) const;
  /// A number strictly greater than lo.
  double positive_number(double hi = std::numeric_limits<double>::infinity()) const;
  long long integer(long long lo, long long hi) const;
  bool boolean() const;
  std::string string() const;
  std::string one_of(const std::vector<std::string>& choices) const;
  Eigen::Vector2d point() const;  ///< [x, y], each coordinate in [-kMaxCoordinate, kMaxCoordinate].

  // Object fields with defaults.
  double number_or(const std::string& key, double fallback, double lo, double hi);
  double positive_or(const std::string& key, double fallback,
                     double hi = std::numeric_limits<double>::infinity());
  long long integer_or(const std::string& key, long long fallback, long long lo, long long hi);

 private:
  struct FlagNaming {
    std::string prefix;
    std::map<std::string, std::string> texts;
  };
  JsonValue(const nlohmann::json& value, std::string file, std::string path, std::shared_ptr<const FlagNaming> flags);
  JsonValue child(const nlohmann::json& value, std::string path) const;
  std::string describe() const;
  std::shared_ptr<const FlagNaming> flags_;  ///< Set for flag values.
  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

}  // namespace porca
