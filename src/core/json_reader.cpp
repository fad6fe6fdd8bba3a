#include "core/json_reader.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>
#include <fstream>
#include <sstream>

#include "core/input_error.h"
#include "core/input_file.h"
#include "core/text_format.h"

namespace porca {

nlohmann::json parse_json_text(const std::string& text, const std::string& name) {
  // The parser would end the document at a NUL byte and ignore what follows: the whole file must
  // be the document.
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    throw InputError(name + ": a NUL byte at offset " + std::to_string(nul) + " (not a JSON text file)");
  }
  try {
    // The depth limit keeps every later walk over the document (and its error messages) from
    // recursing without bound on a hostile file. Each object's keys are checked for repeats: the
    // last of two would silently win.
    std::vector<std::set<std::string>> keys;
    return nlohmann::json::parse(text, [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
      if (depth > kMaxJsonDepth) {
        throw InputError(name + ": nested deeper than " + std::to_string(kMaxJsonDepth) +
                         " levels (no porca file needs more than a few)");
      }
      using E = nlohmann::json::parse_event_t;
      if (event == E::object_start) keys.emplace_back();
      if (event == E::object_end && !keys.empty()) keys.pop_back();
      if (event == E::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second) {
        throw InputError(name + ": key \"" + parsed.get<std::string>() + "\" appears twice in one object (which one is meant?)");
      }
      return true;
    });
  } catch (const nlohmann::json::parse_error& e) {
    // Turn the byte offset into a line and column.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < std::min<std::size_t>(e.byte, text.size()) && i + 1 < e.byte; ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    throw InputError(name + ":" + std::to_string(line) + ":" + std::to_string(col) + ": not valid JSON");
  } catch (const nlohmann::json::exception& e) {
    // out_of_range: a number beyond double range (1e400), and the like.
    std::string what = e.what();
    if (what.size() > 120) what = what.substr(0, 117) + "...";
    throw InputError(name + ": not usable JSON (" + what + ")");
  }
}

nlohmann::json read_json_file(const std::string& path) {
  return parse_json_text(read_input_file(path, kMaxJsonFileBytes, "a JSON file"), path);
}

JsonValue::JsonValue(const nlohmann::json& value, std::string file, std::string path)
    : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

JsonValue::JsonValue(const nlohmann::json& value, std::string file, std::string path,
                     std::shared_ptr<const FlagNaming> flags)
    : flags_(std::move(flags)), value_(&value), file_(std::move(file)), path_(std::move(path)) {}

JsonValue JsonValue::flags(const nlohmann::json& object, std::string prefix, std::map<std::string, std::string> texts) {
  auto naming = std::make_shared<const FlagNaming>(FlagNaming{std::move(prefix), std::move(texts)});
  return JsonValue(object, naming->prefix, "", naming);
}

JsonValue JsonValue::child(const nlohmann::json& value, std::string path) const {
  return JsonValue(value, file_, std::move(path), flags_);
}

std::string JsonValue::describe() const {
  // Containers by their shape (dumping one would walk all of it), scalars as written.
  if (value_->is_object()) return "{...} (an object with " + std::to_string(value_->size()) + " keys)";
  if (value_->is_array()) {
    // A point or a box reads best as written: short arrays of numbers in full.
    const bool short_numbers = value_->size() <= 4 && std::all_of(value_->begin(), value_->end(), [](const auto& e) {
      return e.is_number() || (e.is_array() && e.size() <= 2 && std::all_of(e.begin(), e.end(), [](const auto& x) {
                                 return x.is_number();
                               }));
    });
    if (short_numbers) return value_->dump();
    return "[...] (an array of " + std::to_string(value_->size()) + ")";
  }
  std::string s = value_->dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

void JsonValue::fail(const std::string& what_is_allowed) const {
  if (flags_ && !path_.empty()) {
    const std::string key = path_.substr(1);
    const auto it = flags_->texts.find(key);
    throw InputError(flags_->prefix + key + "=" + (it == flags_->texts.end() ? describe() : it->second) +
                     ": expected " + what_is_allowed);
  }
  throw InputError(file_ + ": " + (path_.empty() ? "/" : path_) + ": value " + describe() +
                   " is not allowed; expected " + what_is_allowed);
}

namespace {
std::string escape_pointer(const std::string& key) {
  std::string out;
  for (const char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}
}  // namespace

bool JsonValue::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

namespace {

/// Levenshtein distance, capped: only small ones matter (a typo, not another word).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// The one of `candidates` `key` is most likely a misspelling of (at most 2 edits, and fewer than
/// half its letters), or empty.
std::string nearest(const std::string& key, const std::set<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(key, c);
    if (d < best_distance && 2 * d < std::max(key.size(), c.size())) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace

JsonValue JsonValue::at(const std::string& key) {
  if (!value_->is_object()) fail("an object");
  read_.insert(key);
  const auto it = value_->find(key);
  if (it == value_->end()) {
    // A key that is here but unknown, and a typo away from the missing one, is the likely cause.
    for (const auto& [k, v] : value_->items()) {
      if (read_.count(k) || nearest(k, {key}).empty()) continue;
      read_.insert(k);  // reported here: finish() need not report it again
      throw InputError(file_ + ": " + path_ + "/" + escape_pointer(k) + ": unknown key '" + k + "', did you mean '" +
                       key + "'? (a required key)");
    }
    throw InputError(file_ + ": " + (path_.empty() ? "/" : path_) + ": missing required key '" +
                     key + "'");
  }
  return child(*it, path_ + "/" + escape_pointer(key));
}

std::optional<JsonValue> JsonValue::find(const std::string& key) {
  if (!value_->is_object()) fail("an object");
  read_.insert(key);
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return child(*it, path_ + "/" + escape_pointer(key));
}

void JsonValue::finish() const {
  if (!value_->is_object()) fail("an object");
  for (const auto& [key, v] : value_->items()) {
    if (!read_.count(key)) {
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
      if (flags_) {
        const auto t = flags_->texts.find(key);
        throw InputError(flags_->prefix + key + "=" + (t == flags_->texts.end() ? v.dump() : t->second) +
                         ": unknown parameter (its parameters: " + known + ")");
      }
      const std::string guess = nearest(key, read_);
      throw InputError(file_ + ": " + path_ + "/" + escape_pointer(key) + ": unknown key '" + key + "'" +
                       (guess.empty() ? "" : ", did you mean '" + guess + "'?") + " (known here: " + known + ")");
    }
  }
}

std::size_t JsonValue::size() const {
  if (!value_->is_array()) fail("an array");
  return value_->size();
}

JsonValue JsonValue::operator[](std::size_t i) const {
  if (!value_->is_array()) fail("an array");
  return child((*value_)[i], path_ + "/" + std::to_string(i));
}

double JsonValue::number(double lo, double hi) const {
  if (!value_->is_number()) fail("a number in [" + format_double(lo) + ", " + format_double(hi) + "]");
  const double x = value_->get<double>();
  if (!std::isfinite(x) || x < lo || x > hi) {
    fail("a number in [" + format_double(lo) + ", " + format_double(hi) + "]");
  }
  return x;
}

double JsonValue::positive_number(double hi) const {
  if (!value_->is_number()) fail("a number in (0, " + format_double(hi) + "]");
  const double x = value_->get<double>();
  if (!std::isfinite(x) || x <= 0.0 || x > hi) fail("a number in (0, " + format_double(hi) + "]");
  return x;
}

long long JsonValue::integer(long long lo, long long hi) const {
  const std::string allowed =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (value_->is_number_integer()) {
    const long long x = value_->get<long long>();
    if (value_->is_number_unsigned() && value_->get<unsigned long long>() >
                                            static_cast<unsigned long long>(hi)) {
      fail(allowed);
    }
    if (x < lo || x > hi) fail(allowed);
    return x;
  }
  if (value_->is_number_float()) {
    const double x = value_->get<double>();
    if (std::isfinite(x) && x == std::floor(x) && x >= static_cast<double>(lo) &&
        x <= static_cast<double>(hi)) {
      return static_cast<long long>(x);
    }
  }
  fail(allowed);
}

bool JsonValue::boolean() const {
  if (!value_->is_boolean()) fail("true or false");
  return value_->get<bool>();
}

std::string JsonValue::string() const {
  if (!value_->is_string()) fail("a string");
  return value_->get<std::string>();
}

std::string JsonValue::one_of(const std::vector<std::string>& choices) const {
  std::string allowed;  // words as a file writes them, or as a flag does
  for (const auto& c : choices) allowed += (allowed.empty() ? "" : " | ") + (flags_ ? c : "\"" + c + "\"");
  if (!value_->is_string()) fail("one of " + allowed);
  const auto s = value_->get<std::string>();
  for (const auto& c : choices) {
    if (c == s) return s;
  }
  fail("one of " + allowed);
}

Eigen::Vector2d JsonValue::point() const {
  if (!value_->is_array() || value_->size() != 2 || !(*value_)[0].is_number() ||
      !(*value_)[1].is_number()) {
    fail("a point [x, y] of two numbers (m)");
  }
  const double x = (*value_)[0].get<double>();
  const double y = (*value_)[1].get<double>();
  if (!(std::fabs(x) <= kMaxCoordinate && std::fabs(y) <= kMaxCoordinate)) {
    fail("a point [x, y] with both coordinates in [-10000, 10000] m");
  }
  return {x, y};
}

double JsonValue::number_or(const std::string& key, double fallback, double lo, double hi) {
  auto v = find(key);
  return v ? v->number(lo, hi) : fallback;
}

double JsonValue::positive_or(const std::string& key, double fallback, double hi) {
  auto v = find(key);
  return v ? v->positive_number(hi) : fallback;
}

long long JsonValue::integer_or(const std::string& key, long long fallback, long long lo,
                                long long hi) {
  auto v = find(key);
  return v ? v->integer(lo, hi) : fallback;
}

}  // namespace porca
