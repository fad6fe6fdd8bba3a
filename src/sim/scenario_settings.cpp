#include "sim/scenario_settings.h"

#include <cmath>
#include <filesystem>

#include "core/input_error.h"
#include "core/text_format.h"
#include "core/json_reader.h"

namespace porca::sim {

std::string ScenarioSetting::text() const { return field + "=" + value.dump(); }

ScenarioSetting parse_setting(const std::string& item, const std::string& flag) {
  require_utf8(item, flag);  // settings are written into manifests (JSON)
  const auto eq = item.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 >= item.size()) {
    throw InputError(flag + " '" + item + "': expected FIELD=VALUE (e.g. crowd.generators.0.count=20)");
  }
  ScenarioSetting s;
  s.field = item.substr(0, eq);
  const std::string text = item.substr(eq + 1);
  try {
    s.value = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    s.value = text;  // a bare word: a string ("new_goal")
  }
  if (s.value.is_number_float() && !std::isfinite(s.value.get<double>())) {
    throw InputError(flag + " '" + item + "': the value is not a finite number");
  }
  return s;
}

std::vector<ScenarioSetting> parse_settings(const std::vector<std::string>& items, const std::string& flag) {
  std::vector<ScenarioSetting> settings;
  settings.reserve(items.size());
  for (const auto& item : items) settings.push_back(parse_setting(item, flag));
  return settings;
}

std::vector<std::string> split_values(const std::string& list) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  bool quoted = false;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const char c = list[i];
    if (quoted) {
      if (c == '\\' && i + 1 < list.size()) {
        cur += c;
        cur += list[++i];
        continue;
      }
      if (c == '"') quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += c;
  }
  out.push_back(cur);
  return out;
}

void apply_settings(nlohmann::json& root, const std::vector<ScenarioSetting>& settings,
                    const std::string& file) {
  for (const auto& s : settings) {
    const auto fail = [&](const std::string& why) {
      return InputError(file + ": --set " + s.text() + ": " + why);
    };
    nlohmann::json* node = &root;
    std::size_t pos = 0;
    while (true) {
      const std::size_t dot = std::min(s.field.find('.', pos), s.field.size());
      const std::string key = s.field.substr(pos, dot - pos);
      if (key.empty()) throw fail("empty name in the field path");
      const bool last = dot == s.field.size();
      if (node->is_array()) {
        if (key.find_first_not_of("0123456789") != std::string::npos || key.size() > 9) {
          throw fail("'" + key + "' is not an index of the array at that point");
        }
        const auto i = static_cast<std::size_t>(std::stoul(key));
        if (i >= node->size()) {
          throw fail("index " + key + " is out of range (the array has " + std::to_string(node->size()) +
                     " elements)");
        }
        node = &(*node)[i];
      } else if (node->is_object()) {
        if (!last && !node->contains(key)) throw fail("the file has no '" + key + "' there");
        node = &(*node)[key];
      } else {
        throw fail("'" + key + "' is inside a value that is neither an object nor an array");
      }
      if (last) break;
      pos = dot + 1;
    }
    *node = s.value;
  }
}

ScenarioPtr load_scenario(const std::string& path, const std::vector<ScenarioSetting>& settings) {
  if (settings.empty()) return load_scenario(path);
  auto json = read_json_file(path);
  std::string described = path;
  described.append(" with --set");
  for (const auto& s : settings) {
    described.push_back(' ');
    described.append(s.text());
  }
  apply_settings(json, settings, path);
  return compile(parse_scenario(json, described, std::filesystem::path(path).stem().string()));
}

}  // namespace porca::sim
