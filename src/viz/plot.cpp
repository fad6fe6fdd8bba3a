#include "viz/plot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include "core/output_file.h"
#include "core/input_error.h"
#include "sim/metric_spec.h"

namespace porca::viz {

namespace fs = std::filesystem;

namespace {

/// The metrics with a plot title (sim/metric_spec.h), key and title, that `rows` hold: those of
/// Table II's always (a summary without them is not one), any other when the first row has it.
std::vector<std::pair<std::string, std::string>> plotted(const nlohmann::json& rows) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const sim::MetricSpec* m : sim::metric_specs()) {
    if (m->plot_title.empty()) continue;
    if (m->table2 || (!rows.empty() && rows[0].is_object() && rows[0].contains(m->name))) {
      out.emplace_back(m->name, m->plot_title);
    }
  }
  return out;
}
const char* kColors[] = {"#7f7f7f", "#ff7f0e", "#9467bd", "#2ca02c", "#d62728", "#1f77b4"};

/// A metric of one row: value and interval, each possibly missing (no qualifying trial).
struct Value {
  std::optional<double> v, lo, hi;
};

/// Reads row[key] = {"value": number|null, "ci95": [number|null, number|null]}.
Value metric(const nlohmann::json& row, const std::string& key, const std::string& where) {
  const auto bad = [&](const std::string& what) {
    return InputError(where + ": /" + key + ": " + what);
  };
  if (!row.contains(key) || !row[key].is_object()) throw bad("expected an object {value, ci95}");
  const auto& m = row[key];
  const auto number = [&](const nlohmann::json& x, const std::string& field) -> std::optional<double> {
    if (x.is_null()) return std::nullopt;
    if (!x.is_number()) throw bad(field + ": expected a number or null");
    const double d = x.get<double>();
    if (!std::isfinite(d)) throw bad(field + ": expected a finite number");
    return d;
  };
  Value out;
  if (!m.contains("value")) throw bad("missing value");
  out.v = number(m["value"], "value");
  if (m.contains("ci95")) {
    if (!m["ci95"].is_array() || m["ci95"].size() != 2) throw bad("ci95: expected [lo, hi]");
    out.lo = number(m["ci95"][0], "ci95/0");
    out.hi = number(m["ci95"][1], "ci95/1");
  }
  return out;
}

std::string text_of(const nlohmann::json& row, const char* key, const std::string& where) {
  if (!row.contains(key) || !row[key].is_string()) {
    throw InputError(where + ": /" + key + ": expected a string");
  }
  return row[key].get<std::string>();
}

/// XML-escaped text.
std::string esc(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

struct Canvas {
  double W = 760, H = 380, left = 60, right = 20, bottom = 60, top = 40;
  double ymax = 1.0;
  double y(double v) const { return H - bottom - (H - bottom - top) * v / ymax; }
  std::ostringstream svg;
  void begin(const std::string& title) {
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
        << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg << "<text x=\"" << left << "\" y=\"22\" font-size=\"14\">" << esc(title) << "</text>\n";
    for (int t = 0; t <= 4; ++t) {
      const double v = ymax * t / 4;
      svg << "<line x1=\"" << left << "\" x2=\"" << W - right << "\" y1=\"" << y(v) << "\" y2=\"" << y(v)
          << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y(v) + 4 << "\" text-anchor=\"end\">"
          << (std::round(v * 100) / 100) << "</text>\n";
    }
  }
  void interval(double x, const Value& m) {
    if (!m.lo || !m.hi) return;
    svg << "<line x1=\"" << x << "\" x2=\"" << x << "\" y1=\"" << y(*m.lo) << "\" y2=\"" << y(*m.hi)
        << "\" stroke=\"black\"/><line x1=\"" << x - 3 << "\" x2=\"" << x + 3 << "\" y1=\"" << y(*m.hi)
        << "\" y2=\"" << y(*m.hi) << "\" stroke=\"black\"/><line x1=\"" << x - 3 << "\" x2=\"" << x + 3
        << "\" y1=\"" << y(*m.lo) << "\" y2=\"" << y(*m.lo) << "\" stroke=\"black\"/>\n";
  }
  /// Room for a legend of `entries` names (several lines when they do not fit on one).
  void make_room_for(std::size_t entries, double width) {
    entry_width = width;
    per_line = std::max<std::size_t>(1, static_cast<std::size_t>((W - left) / entry_width));
    const std::size_t lines = (entries + per_line - 1) / per_line;
    if (lines > 1) {
      H += 16.0 * static_cast<double>(lines - 1);
      bottom += 16.0 * static_cast<double>(lines - 1);
    }
  }
  double entry_width = 130.0;
  std::size_t per_line = 100;
  void legend(const std::vector<std::string>& names) {
    for (std::size_t pi = 0; pi < names.size(); ++pi) {
      const double lx = left + entry_width * static_cast<double>(pi % per_line);
      const double ly = H - 22 - 16.0 * static_cast<double>((names.size() - 1) / per_line - pi / per_line);
      svg << "<rect x=\"" << lx << "\" y=\"" << ly << "\" width=\"10\" height=\"10\" fill=\"" << kColors[pi % 6]
          << "\"/><text x=\"" << lx + 14 << "\" y=\"" << ly + 9 << "\">" << esc(names[pi]) << "</text>\n";
    }
    if (marked_empty) {
      svg << "<text x=\"" << W - right << "\" y=\"" << H - 36 << "\" text-anchor=\"end\" fill=\"#555\">"
          << "n/a: no trial counted (e.g. no success to time)</text>\n";
    }
  }
  void set_scale(const std::string& key, double data_max) {
    ymax = key.find("rate") != std::string::npos ? 1.0 : nice_top(data_max);
  }
  /// The axis top for `data_max`: four ticks of 1, 2, 2.5 or 5 times a power of ten, so that the
  /// labels read 10 / 20 / 30 / 40, not 10.36 / 20.71 / 31.07.
  static double nice_top(double data_max) {
    if (!(data_max > 0)) return 1.0;
    const double raw = data_max / 4;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
      if (m * power >= raw * (1 - 1e-12)) return 4 * m * power;
    }
    return 40 * power;
  }
  bool marked_empty = false;
  /// A bar with nothing to show (no trial counted): a labelled mark, explained under the legend.
  void empty_mark(double x) {
    svg << "<text x=\"" << x << "\" y=\"" << y(0) - 4 << "\" text-anchor=\"middle\" fill=\"#555\">n/a</text>\n";
    marked_empty = true;
  }
  void write(const fs::path& file, Replace replace = Replace::kAllowed) {
    svg << "</svg>\n";
    write_file_atomically(file.string(), svg.str(), replace);
  }
};

/// Before any SVG is written: without `force`, none of those `rows` would make may exist yet;
/// then the directory.
void prepare_plot_dir(const nlohmann::json& rows, const std::string& out_dir, bool force) {
  if (!force) {
    for (const auto& [key, title] : plotted(rows)) {
      std::error_code exists;
      const fs::path file = fs::path(out_dir) / (key + ".svg");
      if (fs::exists(fs::symlink_status(file, exists))) {
        throw InputError(file.string() + ": exists (use --force to overwrite the plots)");
      }
    }
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(out_dir + ": cannot create the directory (" + ec.message() + ")");
}

void add_unique(std::vector<std::string>& v, const std::string& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

}  // namespace

void plot_summary(const nlohmann::json& summary, const std::string& out_dir, const std::string& source,
                  bool force) {
  if (!summary.is_object() || !summary.contains("rows") || !summary["rows"].is_array()) {
    throw InputError(source + ": expected {\"rows\": [...]} (a porca bench summary.json)");
  }
  const auto& rows = summary["rows"];
  std::vector<std::string> planners, scen;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string where = source + ": /rows/" + std::to_string(i);
    if (!rows[i].is_object()) throw InputError(where + ": expected an object");
    add_unique(planners, text_of(rows[i], "planner", where));
    add_unique(scen, text_of(rows[i], "scenario", where));
    for (const auto& [key, title] : plotted(rows)) (void)metric(rows[i], key, where);
  }
  prepare_plot_dir(rows, out_dir, force);
  for (const auto& [key, title] : plotted(rows)) {
    Canvas c;
    double data_max = 0.0;
    for (const auto& r : rows) {
      const Value m = metric(r, key, source);
      data_max = std::max({data_max, m.v.value_or(0.0), m.hi.value_or(0.0)});
    }
    c.set_scale(key, data_max);
    c.begin(title);
    const double group = (c.W - c.left - c.right) / static_cast<double>(std::max<std::size_t>(1, scen.size()));
    const double bar = group / (static_cast<double>(planners.size()) + 1.5);
    for (std::size_t si = 0; si < scen.size(); ++si) {
      const double gx = c.left + group * static_cast<double>(si);
      c.svg << "<text x=\"" << gx + group / 2 << "\" y=\"" << c.H - c.bottom + 18 << "\" text-anchor=\"middle\">"
            << esc(scen[si]) << "</text>\n";
      for (std::size_t pi = 0; pi < planners.size(); ++pi) {
        for (const auto& r : rows) {
          if (r["scenario"] != scen[si] || r["planner"] != planners[pi]) continue;
          const Value m = metric(r, key, source);
          const double x = gx + bar * (0.75 + static_cast<double>(pi));
          if (!m.v) {
            c.empty_mark(x + bar / 2);
            continue;
          }
          c.svg << "<rect x=\"" << x << "\" y=\"" << c.y(*m.v) << "\" width=\"" << bar * 0.9 << "\" height=\""
                << c.y(0) - c.y(*m.v) << "\" fill=\"" << kColors[pi % 6] << "\"/>\n";
          c.interval(x + bar * 0.45, m);
        }
      }
    }
    c.legend(planners);
    c.write(fs::path(out_dir) / (key + ".svg"), force ? Replace::kAllowed : Replace::kNever);
  }
}

void plot_sweep(const nlohmann::json& sweep, const std::string& out_dir, bool force) {
  if (!sweep.is_object() || !sweep.contains("axes") || !sweep["axes"].is_array() || sweep["axes"].empty() ||
      !sweep.contains("rows") || !sweep["rows"].is_array()) {
    throw InputError(out_dir + ": sweep.json: expected {\"axes\": [...], \"rows\": [...]} (a porca sweep)");
  }
  // The first axis along x; a line per planner and combination of the other axes' values.
  const auto& axis = sweep.at("axes").at(0);
  const std::string name = axis.at("name");
  std::vector<std::string> values;
  for (const auto& v : axis.at("values")) values.push_back(v.get<std::string>());
  // Numeric axes to scale.
  std::vector<double> xs;
  bool numeric = true;
  for (const auto& v : values) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    numeric = numeric && end && *end == '\0' && std::isfinite(x);
    xs.push_back(x);
  }
  if (!numeric) {
    for (std::size_t i = 0; i < xs.size(); ++i) xs[i] = static_cast<double>(i);
  }
  const double xmin = *std::min_element(xs.begin(), xs.end()), xmax = *std::max_element(xs.begin(), xs.end());
  const auto series_of = [&](const nlohmann::json& r) {
    std::string label = r.at("planner").get<std::string>();
    for (std::size_t a = 1; a < sweep["axes"].size(); ++a) {
      const std::string other = sweep["axes"][a].at("name");
      label += (a == 1 ? " " : ", ") + other + "=" + r.at("axes").at(other).get<std::string>();
    }
    return label;
  };
  std::vector<std::string> series;
  for (const auto& r : sweep.at("rows")) add_unique(series, series_of(r));
  prepare_plot_dir(sweep["rows"], out_dir, force);
  for (const auto& [key, title] : plotted(sweep["rows"])) {
    Canvas c;
    c.make_room_for(series.size(), sweep["axes"].size() > 1 ? 230.0 : 130.0);
    double data_max = 0.0;
    for (const auto& r : sweep["rows"]) {
      const Value m = metric(r, key, "sweep.json");
      data_max = std::max({data_max, m.v.value_or(0.0), m.hi.value_or(0.0)});
    }
    c.set_scale(key, data_max);
    c.begin(title + " against " + name);
    const auto x_of = [&](double x) {
      const double span = xmax > xmin ? xmax - xmin : 1.0;
      return c.left + 30 + (c.W - c.left - c.right - 60) * (x - xmin) / span;
    };
    for (std::size_t i = 0; i < values.size(); ++i) {
      c.svg << "<text x=\"" << x_of(xs[i]) << "\" y=\"" << c.H - c.bottom + 18 << "\" text-anchor=\"middle\">"
            << esc(values[i]) << "</text>\n";
    }
    c.svg << "<text x=\"" << (c.W + c.left) / 2 << "\" y=\"" << c.H - c.bottom + 34 << "\" text-anchor=\"middle\">"
          << esc(name) << "</text>\n";
    for (std::size_t si = 0; si < series.size(); ++si) {
      std::string points;
      for (std::size_t i = 0; i < values.size(); ++i) {
        for (const auto& r : sweep["rows"]) {
          if (series_of(r) != series[si] || r["axes"][name] != values[i]) continue;
          const Value m = metric(r, key, "sweep.json");
          if (!m.v) continue;
          const double x = x_of(xs[i]) + 3.0 * (static_cast<double>(si) - 0.5 * static_cast<double>(series.size()));
          points += std::to_string(x) + "," + std::to_string(c.y(*m.v)) + " ";
          c.svg << "<circle cx=\"" << x << "\" cy=\"" << c.y(*m.v) << "\" r=\"3\" fill=\"" << kColors[si % 6] << "\"/>\n";
          c.interval(x, m);
        }
      }
      // Past six series the colours repeat: dashes tell them apart.
      c.svg << "<polyline fill=\"none\" stroke=\"" << kColors[si % 6] << "\" stroke-width=\"1.5\""
            << (si >= 6 ? " stroke-dasharray=\"6 3\"" : "") << " points=\"" << points << "\"/>\n";
    }
    c.legend(series);
    c.write(fs::path(out_dir) / (key + ".svg"), force ? Replace::kAllowed : Replace::kNever);
  }
}

}  // namespace porca::viz
