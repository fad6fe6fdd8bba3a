#include "bench/summary.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/stats.h"
#include "core/text_format.h"

namespace porca::bench {

namespace {

nlohmann::json rate(long long k, long long n) {
  const auto ci = core::wilson_interval(k, n);
  return {{"value", n > 0 ? nlohmann::json(static_cast<double>(k) / static_cast<double>(n)) : nlohmann::json(nullptr)},
          {"ci95", {ci[0], ci[1]}},
          {"count", k},
          {"of", n}};
}

nlohmann::json mean(const std::vector<double>& v) {
  const auto m = core::mean_interval(v);
  if (m.n == 0) return {{"value", nullptr}, {"ci95", {nullptr, nullptr}}, {"n", 0}};
  return {{"value", m.mean}, {"ci95", {m.ci95[0], m.ci95[1]}}, {"n", m.n}};
}

/// The row's value of one metric from its counted trials' values (metric_spec.h, Aggregate).
nlohmann::json aggregate(sim::Aggregate how, const std::vector<double>& v) {
  using A = sim::Aggregate;
  switch (how) {
    case A::kRate: {
      const auto k = std::count_if(v.begin(), v.end(), [](double x) { return x != 0.0; });
      return rate(static_cast<long long>(k), static_cast<long long>(v.size()));
    }
    case A::kMean: return mean(v);
    case A::kCount: {
      long long sum = 0;
      for (const double x : v) sum += static_cast<long long>(x);
      return sum;
    }
    case A::kAverage: return v.empty() ? nlohmann::json(nullptr) : nlohmann::json(core::mean_interval(v).mean);
    case A::kMin: return v.empty() ? nlohmann::json(nullptr) : nlohmann::json(*std::min_element(v.begin(), v.end()));
    case A::kMax: return v.empty() ? nlohmann::json(nullptr) : nlohmann::json(*std::max_element(v.begin(), v.end()));
    case A::kMedian: return v.empty() ? nlohmann::json(nullptr) : nlohmann::json(core::nearest_rank(v, 0.5));
  }
  return nullptr;
}

/// "a.b" -> {"a", "b"}; "a" -> {"a", ""}.
std::pair<std::string, std::string> split_name(const std::string& name) {
  const auto dot = name.find('.');
  if (dot == std::string::npos) return {name, ""};
  return {name.substr(0, dot), name.substr(dot + 1)};
}

bool has_interval(sim::Aggregate how) { return how == sim::Aggregate::kRate || how == sim::Aggregate::kMean; }

}  // namespace

const nlohmann::json& metric_value(const nlohmann::json& row, const std::string& name) {
  static const nlohmann::json null;
  const auto [outer, inner] = split_name(name);
  if (!row.contains(outer)) return null;
  if (inner.empty()) return row.at(outer);
  return row.at(outer).is_object() && row.at(outer).contains(inner) ? row.at(outer).at(inner) : null;
}

nlohmann::json summarize(const std::vector<sim::TrialResult>& results,
                         const std::vector<std::pair<std::string, std::string>>& order) {
  std::map<std::pair<std::string, std::string>, std::vector<const sim::TrialResult*>> groups;
  for (const auto& r : results) groups[{r.scenario, r.planner}].push_back(&r);
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& key : order) {
    auto& g = groups[key];
    std::sort(g.begin(), g.end(), [](const sim::TrialResult* a, const sim::TrialResult* b) {
      return a->seed < b->seed;
    });
    nlohmann::json row;
    row["scenario"] = key.first;
    row["planner"] = key.second;
    row["trials"] = static_cast<long long>(g.size());
    row["successes"] = static_cast<long long>(
        std::count_if(g.begin(), g.end(), [](const sim::TrialResult* r) { return r->reached_goal; }));
    for (const sim::MetricSpec* m : sim::metric_specs()) {
      std::vector<double> values;
      for (const auto* r : g) {
        if (m->over == sim::Over::kSuccessfulTrials && !r->reached_goal) continue;
        if (const auto v = sim::trial_value(*m, *r)) values.push_back(*v);
      }
      const auto [outer, inner] = split_name(m->name);
      if (inner.empty()) {
        row[outer] = aggregate(m->how, values);
      } else {
        row[outer][inner] = aggregate(m->how, values);
      }
    }
    // The planner's own statistics (planner_stats in trial records): each one's mean over the
    // trials that report it, whatever the planner calls them.
    std::vector<std::pair<std::string, std::vector<double>>> stats;
    for (const auto* r : g) {
      for (const auto& stat : r->planner_stats) {
        auto it = std::find_if(stats.begin(), stats.end(), [&](const auto& s) { return s.first == stat.first; });
        if (it == stats.end()) it = stats.insert(stats.end(), {stat.first, {}});
        it->second.push_back(stat.second);
      }
    }
    for (const auto& [name, values] : stats) row["planner_stats"][name] = core::mean_interval(values).mean;
    rows.push_back(row);
  }
  return {{"rows", rows}};
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string summary_csv(const nlohmann::json& summary, const std::vector<std::string>& axes) {
  const auto num = [](const nlohmann::json& v) -> std::string {
    if (v.is_null()) return "";
    if (v.is_number_integer()) return std::to_string(v.get<long long>());
    return format_double(v.get<double>());
  };
  std::string out;
  for (const auto& a : axes) out += csv_field(a) + ",";
  out += "scenario,planner,trials,successes";
  for (const sim::MetricSpec* m : sim::metric_specs()) {
    std::string column = m->name;
    std::replace(column.begin(), column.end(), '.', '_');
    out += "," + column;
    if (has_interval(m->how)) out += "," + column + "_lo," + column + "_hi";
  }
  out += "\n";
  for (const auto& r : summary.at("rows")) {
    std::vector<std::string> f;
    for (const auto& a : axes) {
      const auto& v = r.at("axes").at(a);
      f.push_back(csv_field(v.is_string() ? v.get<std::string>() : v.dump()));
    }
    for (const char* key : {"scenario", "planner"}) f.push_back(csv_field(r.at(key).get<std::string>()));
    f.push_back(num(r.at("trials")));
    f.push_back(num(r.at("successes")));
    for (const sim::MetricSpec* m : sim::metric_specs()) {
      const nlohmann::json& v = metric_value(r, m->name);
      if (!has_interval(m->how)) {
        f.push_back(v.is_object() ? "" : num(v));
        continue;
      }
      const bool ok = v.is_object() && v.contains("value") && v.contains("ci95") && v["ci95"].is_array() &&
                      v["ci95"].size() == 2;
      f.push_back(ok ? num(v["value"]) : "");
      f.push_back(ok ? num(v["ci95"][0]) : "");
      f.push_back(ok ? num(v["ci95"][1]) : "");
    }
    for (std::size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + f[i];
    out += "\n";
  }
  return out;
}

}  // namespace porca::bench
