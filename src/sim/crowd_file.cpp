#include "sim/crowd_file.h"

#include "core/json_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/input_error.h"
#include "core/input_file.h"
#include "core/text_format.h"

namespace porca {

namespace {

constexpr std::array<const char*, 10> kRequiredColumns = {
    "id", "x", "y", "vx", "vy", "radius", "max_speed", "goal_x", "goal_y", "pref_speed"};

std::string in_quotes(std::string_view s) {
  std::string q;
  q.reserve(s.size() + 2);
  q.push_back('\'');
  q.append(s);
  q.push_back('\'');
  return q;
}

}  // namespace

std::vector<CrowdAgentSpec> read_agents_csv(const std::string& path) {
  std::istringstream in(without_bom(read_input_file(path, kMaxCsvFileBytes, "an agents CSV file")));

  std::string line;
  std::size_t line_no = 0;
  // Header: the first non-blank line.
  std::map<std::string, std::size_t, std::less<>> column;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const auto fields = split_csv_line(line);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::string name(fields[i]);
      const bool known = name == "pvx" || name == "pvy" ||
                         std::find(kRequiredColumns.begin(), kRequiredColumns.end(), name) !=
                             kRequiredColumns.end();
      if (!known) {
        throw InputError(path + ":" + std::to_string(line_no) + ": unknown column " +
                         in_quotes(name) +
                         " (expected id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed"
                         " and optionally pvx,pvy)");
      }
      if (!column.emplace(name, i).second) {
        throw InputError(path + ":" + std::to_string(line_no) + ": column " + in_quotes(name) +
                         " appears twice");
      }
    }
    break;
  }
  if (column.empty()) {
    throw InputError(path + ": empty file (expected a header line "
                            "id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed)");
  }
  for (const char* name : kRequiredColumns) {
    if (!column.contains(name)) {
      throw InputError(path + ":" + std::to_string(line_no) + ": missing column " + in_quotes(name));
    }
  }
  const bool has_pvx = column.contains("pvx");
  const bool has_pvy = column.contains("pvy");
  if (has_pvx != has_pvy) {
    throw InputError(path + ":" + std::to_string(line_no) + ": column " +
                     in_quotes(has_pvx ? "pvx" : "pvy") + " needs its partner " +
                     in_quotes(has_pvx ? "pvy" : "pvx"));
  }

  std::vector<CrowdAgentSpec> specs;
  std::set<long long> ids;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const auto fields = split_csv_line(line);
    const std::string where = path + ":" + std::to_string(line_no);
    if (fields.size() != column.size()) {
      throw InputError(where + ": expected " + std::to_string(column.size()) + " fields, found " +
                       std::to_string(fields.size()));
    }
    const auto number = [&](const char* name) {
      const std::string_view text = fields[column.find(name)->second];
      const auto v = parse_double(text);
      if (!v) {
        throw InputError(where + ": field " + in_quotes(name) + ": " + in_quotes(text) +
                         " is not a finite number");
      }
      return *v;
    };
    const auto non_negative = [&](const char* name) {
      const double v = number(name);
      if (v < 0.0) {
        throw InputError(where + ": field " + in_quotes(name) + ": " + format_double(v) +
                         " is negative (must be >= 0)");
      }
      return v;
    };

    CrowdAgentSpec s;
    const std::string_view id_text = fields[column.find("id")->second];
    const auto id = parse_integer(id_text);
    if (!id) throw InputError(where + ": field 'id': " + in_quotes(id_text) + " is not an integer");
    if (!ids.insert(*id).second) {
      throw InputError(where + ": field 'id': " + in_quotes(id_text) + " is a duplicate id");
    }
    s.id = *id;
    s.agent.position = {number("x"), number("y")};
    s.agent.velocity = {number("vx"), number("vy")};
    s.agent.radius = non_negative("radius");
    s.agent.max_speed = non_negative("max_speed");
    s.goal = {number("goal_x"), number("goal_y")};
    s.pref_speed = non_negative("pref_speed");
    if (has_pvx) s.fixed_pref_velocity = models::Vec2(number("pvx"), number("pvy"));
    specs.push_back(s);
  }
  if (specs.empty()) throw InputError(path + ": no agents (only a header)");
  return specs;
}

void validate_polygon(const models::Polygon& polygon, const std::string& where) {
  if (polygon.size() < 3) {
    throw InputError(where + ": polygon has " + std::to_string(polygon.size()) +
                     " vertices (at least 3 needed)");
  }
  double twice_area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    twice_area += a.x() * b.y() - a.y() * b.x();
  }
  if (!(twice_area > 0.0)) {
    throw InputError(where + ": polygon is " +
                     std::string(twice_area < 0.0 ? "clockwise" : "degenerate (zero area)") +
                     " (vertices must be counter-clockwise)");
  }
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (polygon[i] == polygon[(i + 1) % polygon.size()]) {
      throw InputError(where + ": vertices " + std::to_string(i) + " and " +
                       std::to_string((i + 1) % polygon.size()) + " coincide");
    }
  }
}

std::vector<models::Polygon> read_obstacles_json(const std::string& path) {
  const nlohmann::json doc = read_json_file(path);
  if (!doc.is_object() || !doc.contains("obstacles")) {
    throw InputError(path + ": expected an object {\"obstacles\": [...]}");
  }
  for (const auto& [key, value] : doc.items()) {
    if (key != "obstacles") throw InputError(path + ": /" + key + ": unknown key");
  }
  const auto& list = doc["obstacles"];
  if (!list.is_array()) throw InputError(path + ": /obstacles: expected an array of polygons");
  std::vector<models::Polygon> polygons;
  for (std::size_t p = 0; p < list.size(); ++p) {
    const std::string where = path + ": /obstacles/" + std::to_string(p);
    if (!list[p].is_array()) throw InputError(where + ": expected an array of [x, y] vertices");
    models::Polygon polygon;
    for (std::size_t v = 0; v < list[p].size(); ++v) {
      const auto& vertex = list[p][v];
      const std::string vwhere = where + "/" + std::to_string(v);
      if (!vertex.is_array() || vertex.size() != 2 || !vertex[0].is_number() ||
          !vertex[1].is_number()) {
        throw InputError(vwhere + ": expected [x, y] with two numbers, got " + vertex.dump());
      }
      const double x = vertex[0].get<double>();
      const double y = vertex[1].get<double>();
      if (!std::isfinite(x) || !std::isfinite(y)) {
        throw InputError(vwhere + ": coordinates must be finite, got " + vertex.dump());
      }
      polygon.emplace_back(x, y);
    }
    validate_polygon(polygon, where);
    polygons.push_back(std::move(polygon));
  }
  return polygons;
}

}  // namespace porca
