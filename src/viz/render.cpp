#include "viz/render.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <vector>

#include "core/input_error.h"
#include "sim/trace.h"

namespace porca::viz {

namespace {

const char* kIntentionColors[] = {"#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e",
                                  "#17becf", "#e377c2", "#8c564b", "#bcbd22"};

std::string intention_color(const nlohmann::json& intention) {
  if (intention.is_string()) return "#7f7f7f";  // stop
  const long long k = intention.get<long long>();
  return kIntentionColors[static_cast<std::size_t>(((k % 8) + 8) % 8)];
}

std::string speed_color(double speed, double max_speed) {
  const double x = max_speed > 0 ? std::clamp(speed / max_speed, 0.0, 1.0) : 0.0;
  std::ostringstream s;
  s << "hsl(" << static_cast<int>(240.0 * (1.0 - x)) << ",80%,45%)";
  return s.str();
}

void polyline(std::ostringstream& svg, const std::vector<std::pair<double, double>>& pts,
              const std::string& style) {
  if (pts.size() < 2) return;
  svg << "<polyline fill=\"none\" " << style << " points=\"";
  for (const auto& [x, y] : pts) svg << x << "," << y << " ";
  svg << "\"/>\n";
}

/// An imported scenario's recording: the human driver's drive on the same clip (green, with its
/// footprints at the same interval as ours) and the other recorded vehicles' tracks (grey).
void draw_recording(std::ostringstream& svg, const nlohmann::json& map, const nlohmann::json& steps,
                    double interval) {
  const double len = map.at("vehicle").at("length"), wid = map.at("vehicle").at("width");
  std::vector<std::pair<double, double>> drive;
  double next_t = 0.0;
  for (const auto& row : map.at("recorded_vehicle_track")) {
    const double t = row.at(0), x = row.at(1), y = row.at(2), h = row.at(3);
    drive.emplace_back(x, y);
    if (t + 1e-9 >= next_t) {
      next_t += interval;
      svg << "<rect x=\"" << -len / 2 << "\" y=\"" << -wid / 2 << "\" width=\"" << len << "\" height=\"" << wid
          << "\" transform=\"translate(" << x << "," << y << ") rotate(" << h * 180.0 / M_PI
          << ")\" fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"0.04\" stroke-dasharray=\"0.15,0.1\"/>\n";
    }
  }
  polyline(svg, drive, "stroke=\"#2ca02c\" stroke-width=\"0.08\" stroke-dasharray=\"0.4,0.2\"");
  std::map<long long, std::vector<std::pair<double, double>>> others;
  for (const auto& st : steps) {
    if (!st.contains("vehicles")) continue;
    for (const auto& v : st.at("vehicles")) others[v.at(0).get<long long>()].emplace_back(v.at(1), v.at(2));
  }
  for (const auto& [id, track] : others) polyline(svg, track, "stroke=\"#777\" stroke-width=\"0.3\" stroke-opacity=\"0.4\"");
}

void draw_points(std::ostringstream& svg, const nlohmann::json& pts, const std::string& stroke) {
  std::vector<std::pair<double, double>> p;
  for (const auto& v : pts) p.emplace_back(v.at(0).get<double>(), v.at(1).get<double>());
  polyline(svg, p, stroke);
}

/// The static map: obstacles, the intentions' goals, the first path and the vehicle's goal.
void draw_map(std::ostringstream& svg, const nlohmann::json& trace) {
  const auto& map = trace.at("map");
  for (const auto& poly : map.at("obstacles")) {
    svg << "<polygon fill=\"#888\" stroke=\"#444\" stroke-width=\"0.04\" points=\"";
    for (const auto& v : poly) svg << v.at(0).get<double>() << "," << v.at(1).get<double>() << " ";
    svg << "\"/>\n";
  }
  int gi = 0;
  for (const auto& g : map.at("goals")) {
    svg << "<circle cx=\"" << g.at(0).get<double>() << "\" cy=\"" << g.at(1).get<double>()
        << "\" r=\"0.5\" fill=\"none\" stroke=\"" << kIntentionColors[gi % 8]
        << "\" stroke-width=\"0.12\"/>\n";
    ++gi;
  }
  draw_points(svg, trace.at("path"), "stroke=\"#444\" stroke-width=\"0.06\" stroke-dasharray=\"0.3,0.2\"");
  const auto& vg = map.at("vehicle").at("goal");
  svg << "<circle cx=\"" << vg.at(0).get<double>() << "\" cy=\"" << vg.at(1).get<double>() << "\" r=\""
      << map.at("vehicle").at("goal_tolerance").get<double>()
      << "\" fill=\"#d62728\" fill-opacity=\"0.15\" stroke=\"#d62728\" stroke-width=\"0.05\"/>\n";
}

/// Pedestrian trails, split where the intention changes, and their final positions.
void draw_pedestrians(std::ostringstream& svg, const nlohmann::json& steps) {
  std::map<int, std::vector<std::pair<double, double>>> trail;
  std::map<int, std::string> trail_color;
  std::ostringstream trails;
  trails.precision(3);
  trails << std::fixed;
  const int stride = std::max<int>(1, static_cast<int>(steps.size() / 600));
  for (std::size_t s = 0; s < steps.size(); s += static_cast<std::size_t>(stride)) {
    for (const auto& p : steps[s].at("pedestrians")) {
      const int id = p.at(0).get<int>();
      const std::string color = intention_color(p.at(5));
      auto& t = trail[id];
      if (trail_color.count(id) && trail_color[id] != color) {
        polyline(trails, t, "stroke=\"" + trail_color[id] + "\" stroke-width=\"0.05\" stroke-opacity=\"0.6\"");
        t.erase(t.begin(), t.end() - 1);
      }
      trail_color[id] = color;
      t.emplace_back(p.at(1).get<double>(), p.at(2).get<double>());
    }
  }
  for (const auto& [id, t] : trail) {
    polyline(trails, t, "stroke=\"" + trail_color[id] + "\" stroke-width=\"0.05\" stroke-opacity=\"0.6\"");
  }
  svg << trails.str();
  if (!steps.empty()) {
    for (const auto& p : steps.back().at("pedestrians")) {
      svg << "<circle cx=\"" << p.at(1).get<double>() << "\" cy=\"" << p.at(2).get<double>()
          << "\" r=\"0.3\" fill=\"" << intention_color(p.at(5)) << "\" fill-opacity=\"0.5\"/>\n";
    }
  }
}

/// Our vehicle: footprints at intervals coloured by speed, re-planned paths, collisions, its track.
void draw_vehicle(std::ostringstream& svg, const nlohmann::json& map, const nlohmann::json& steps, double interval) {
  const double len = map.at("vehicle").at("length"), wid = map.at("vehicle").at("width");
  const double vmax = map.at("vehicle").at("max_speed");
  double next_t = 0.0;
  std::vector<std::pair<double, double>> vtrack;
  for (const auto& st : steps) {
    const double t = st.at("t");
    const auto& v = st.at("vehicle");
    const double x = v.at("x"), y = v.at("y"), h = v.at("heading"), sp = v.at("speed");
    vtrack.emplace_back(x, y);
    if (t + 1e-9 >= next_t) {
      next_t += interval;
      svg << "<rect x=\"" << -len / 2 << "\" y=\"" << -wid / 2 << "\" width=\"" << len
          << "\" height=\"" << wid << "\" transform=\"translate(" << x << "," << y << ") rotate("
          << h * 180.0 / M_PI << ")\" fill=\"" << speed_color(sp, vmax)
          << "\" fill-opacity=\"0.35\" stroke=\"" << speed_color(sp, vmax)
          << "\" stroke-width=\"0.03\"/>\n";
    }
    if (st.contains("path")) {
      draw_points(svg, st.at("path"), "stroke=\"#999\" stroke-width=\"0.03\" stroke-opacity=\"0.5\"");
    }
    for (const auto& c : st.at("collisions")) {
      for (const auto& p : st.at("pedestrians")) {
        if (p.at(0) == c) {
          const double px = p.at(1), py = p.at(2);
          svg << "<path d=\"M" << px - 0.4 << "," << py - 0.4 << " L" << px + 0.4 << ","
              << py + 0.4 << " M" << px - 0.4 << "," << py + 0.4 << " L" << px + 0.4 << ","
              << py - 0.4 << "\" stroke=\"#d62728\" stroke-width=\"0.12\"/>\n";
        }
      }
    }
  }
  polyline(svg, vtrack, "stroke=\"#000\" stroke-width=\"0.05\"");
}

}  // namespace

std::string render_trace_svg(const nlohmann::json& trace, const RenderStyle& style,
                             const nlohmann::json* path_overlay, const std::string& source) {
  sim::check_trace_format(trace, source);
  if (!trace.contains("steps") || !trace["steps"].is_array()) {
    throw InputError(source + ": not a porca trace (expected \"format\": \"" + sim::kTraceFormat + "\")");
  }
  try {
    const auto& map = trace.at("map");
    const auto& b = map.at("bounds");
    const double x0 = b.at(0).at(0), y0 = b.at(0).at(1), x1 = b.at(1).at(0), y1 = b.at(1).at(1);
    const double k = style.scale;
    std::ostringstream svg;
    svg.precision(4);
    svg << std::fixed;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << (x1 - x0) * k << "\" height=\""
        << (y1 - y0) * k + 40 << "\" viewBox=\"" << x0 << " " << -y1 - 2 << " " << x1 - x0 << " "
        << y1 - y0 + 2 << "\">\n";
    svg << "<rect x=\"" << x0 << "\" y=\"" << -y1 << "\" width=\"" << x1 - x0 << "\" height=\""
        << y1 - y0 << "\" fill=\"#fbfbf8\" stroke=\"#333\" stroke-width=\"0.05\"/>\n";
    svg << "<g transform=\"scale(1,-1)\">\n";
    draw_map(svg, trace);
    const auto& steps = trace.at("steps");
    draw_pedestrians(svg, steps);
    draw_vehicle(svg, map, steps, style.interval);
    if (map.contains("recorded_vehicle_track")) draw_recording(svg, map, steps, style.interval);
    if (path_overlay) {
      if (!path_overlay->is_object() || !path_overlay->contains("points")) {
        throw InputError("the --path file: expected {\"points\": [[x, y], ...]}");
      }
      draw_points(svg, path_overlay->at("points"), "stroke=\"#d62728\" stroke-width=\"0.08\"");
    }
    svg << "</g>\n";
    const auto& r = trace.value("result", nlohmann::json::object());
    svg << "<text x=\"" << x0 + 0.3 << "\" y=\"" << -y1 - 0.6
        << "\" font-size=\"0.6\" font-family=\"sans-serif\">" << trace.value("scenario", "")
        << " / " << trace.value("planner", "") << " / seed " << trace.value("seed", std::uint64_t{0})
        << (r.value("reached_goal", false) ? " / reached in " : " / not reached after ")
        << r.value("travel_time_s", 0.0) << " s / collisions " << r.value("collisions", 0)
        << "</text>\n";
    svg << "</svg>\n";
    return svg.str();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": malformed trace (" + std::string(e.what()).substr(0, 160) + ")");
  }
}

}  // namespace porca::viz
