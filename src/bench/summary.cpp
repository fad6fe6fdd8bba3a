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

double pct(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

}  // namespace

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
    long long successes = 0, collided = 0, collided_all = 0, timeouts = 0, collisions = 0, touched = 0;
    std::vector<double> travel, accel, speed, clearance, p50, p95, pmax, trials_per, realtime;
    for (const auto* r : g) {
      collided_all += r->collided;
      timeouts += r->timeouts;
      collisions += r->collisions;
      p50.push_back(r->planning_ms_p50);
      p95.push_back(r->planning_ms_p95);
      pmax.push_back(r->planning_ms_max);
      trials_per.push_back(r->planner_stat("trials"));
      realtime.push_back(r->realtime_factor);
      if (std::isfinite(r->min_clearance_m)) clearance.push_back(r->min_clearance_m);
      if (!r->reached_goal) continue;
      ++successes;
      collided += r->collided;
      touched += r->contacts > 0;
      travel.push_back(r->travel_time_s);
      accel.push_back(static_cast<double>(r->accelerations + r->decelerations));
      speed.push_back(r->mean_speed);
    }
    const long long n = static_cast<long long>(g.size());
    nlohmann::json row;
    row["scenario"] = key.first;
    row["planner"] = key.second;
    row["trials"] = n;
    row["successes"] = successes;
    row["success_rate"] = rate(successes, n);
    row["collision_rate"] = rate(collided, successes);
    row["travel_time_s"] = mean(travel);
    row["accel_decel"] = mean(accel);
    row["mean_speed"] = mean(speed);
    row["collision_rate_all_trials"] = rate(collided_all, n);
    row["contact_rate"] = rate(touched, successes);
    row["collisions_total"] = collisions;
    row["min_clearance_m"] = {{"mean", mean(clearance)["value"]},
                              {"min", clearance.empty() ? nlohmann::json(nullptr)
                                                        : nlohmann::json(*std::min_element(clearance.begin(), clearance.end()))}};
    row["planning_ms"] = {{"p50_median", pct(p50, 0.5)}, {"p95_median", pct(p95, 0.5)},
                          {"max", pmax.empty() ? 0.0 : *std::max_element(pmax.begin(), pmax.end())}};
    row["despot_trials_per_decision"] = mean(trials_per)["value"];
    row["timeouts"] = timeouts;
    row["realtime_factor"] = {
        {"median", pct(realtime, 0.5)},
        {"min", realtime.empty() ? 0.0 : *std::min_element(realtime.begin(), realtime.end())}};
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
  out +=
      "scenario,planner,trials,successes,success_rate,success_rate_lo,success_rate_hi,"
      "collision_rate,collision_rate_lo,collision_rate_hi,travel_time_s,travel_time_s_lo,"
      "travel_time_s_hi,accel_decel,accel_decel_lo,accel_decel_hi,mean_speed,"
      "collision_rate_all_trials,contact_rate,collisions_total,min_clearance_m_mean,min_clearance_m_min,"
      "planning_ms_p50_median,planning_ms_p95_median,planning_ms_max,despot_trials_per_decision,"
      "timeouts,realtime_factor_median,realtime_factor_min\n";
  for (const auto& r : summary.at("rows")) {
    std::vector<std::string> f;
    for (const auto& a : axes) {
      const auto& v = r.at("axes").at(a);
      f.push_back(csv_field(v.is_string() ? v.get<std::string>() : v.dump()));
    }
    for (const char* key : {"scenario", "planner"}) f.push_back(csv_field(r[key].get<std::string>()));
    f.push_back(num(r["trials"]));
    f.push_back(num(r["successes"]));
    for (const char* m : {"success_rate", "collision_rate", "travel_time_s", "accel_decel"}) {
      f.push_back(num(r[m]["value"]));
      f.push_back(num(r[m]["ci95"][0]));
      f.push_back(num(r[m]["ci95"][1]));
    }
    f.push_back(num(r["mean_speed"]["value"]));
    f.push_back(num(r["collision_rate_all_trials"]["value"]));
    f.push_back(num(r["contact_rate"]["value"]));
    f.push_back(num(r["collisions_total"]));
    f.push_back(num(r["min_clearance_m"]["mean"]));
    f.push_back(num(r["min_clearance_m"]["min"]));
    f.push_back(num(r["planning_ms"]["p50_median"]));
    f.push_back(num(r["planning_ms"]["p95_median"]));
    f.push_back(num(r["planning_ms"]["max"]));
    f.push_back(num(r["despot_trials_per_decision"]));
    f.push_back(num(r["timeouts"]));
    f.push_back(num(r["realtime_factor"]["median"]));
    f.push_back(num(r["realtime_factor"]["min"]));
    for (std::size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + f[i];
    out += "\n";
  }
  return out;
}

}  // namespace porca::bench
