#include "bench/regression.h"

#include <cmath>
#include <set>

#include "core/input_error.h"
#include "core/text_format.h"

namespace porca::bench {

namespace {

const std::set<std::string> kRowKeys = {"scenario", "planner", "min_success_rate", "max_success_rate",
                                        "max_collision_rate"};

/// A summary row's rate value (null: no qualifying trial, read as 0).
double rate(const nlohmann::json& row, const char* key, const std::string& where) {
  if (!row.contains(key) || !row[key].is_object() || !row[key].contains("value")) {
    throw InputError(where + ": /" + key + "/value: missing (not a porca bench summary)");
  }
  const auto& v = row[key]["value"];
  if (v.is_null()) return 0.0;
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw InputError(where + ": /" + key + "/value: expected a number or null");
  }
  return v.get<double>();
}

std::string string_field(const nlohmann::json& row, const char* key, const std::string& where) {
  if (!row.is_object() || !row.contains(key) || !row[key].is_string()) {
    throw InputError(where + ": /" + key + ": expected a string");
  }
  return row[key].get<std::string>();
}

}  // namespace

RegressionResult check_regression(const nlohmann::json& summary, const std::string& summary_name,
                                  const nlohmann::json& th, const std::string& th_name, bool only_present) {
  if (!th.is_object() || !th.contains("rows") || !th["rows"].is_array()) {
    throw InputError(th_name + ": expected {\"rows\": [...]}");
  }
  if (th["rows"].empty()) throw InputError(th_name + ": /rows: no thresholds (an empty check passes nothing)");
  if (!summary.is_object() || !summary.contains("rows") || !summary["rows"].is_array()) {
    throw InputError(summary_name + ": expected {\"rows\": [...]} (a porca bench summary.json)");
  }
  RegressionResult out;
  for (std::size_t i = 0; i < th["rows"].size(); ++i) {
    const auto& t = th["rows"][i];
    const std::string where = th_name + ": /rows/" + std::to_string(i);
    if (!t.is_object()) throw InputError(where + ": expected an object");
    int bounds = 0;
    for (const auto& [key, value] : t.items()) {
      if (!kRowKeys.count(key)) {
        throw InputError(where + "/" + key + ": unknown key (allowed: scenario, planner, min_success_rate, "
                         "max_success_rate, max_collision_rate)");
      }
      if (key == "scenario" || key == "planner") continue;
      if (!value.is_number() || !(value.get<double>() >= 0.0 && value.get<double>() <= 1.0)) {
        throw InputError(where + "/" + key + ": value " + value.dump() + " is not allowed; expected a rate in [0, 1]");
      }
      ++bounds;
    }
    const std::string scenario = string_field(t, "scenario", where), planner = string_field(t, "planner", where);
    if (bounds == 0) throw InputError(where + ": no bound (min_success_rate, max_success_rate or max_collision_rate)");
    const std::string name = scenario + "/" + planner;
    const nlohmann::json* row = nullptr;
    for (std::size_t k = 0; k < summary["rows"].size(); ++k) {
      const auto& r = summary["rows"][k];
      const std::string rw = summary_name + ": /rows/" + std::to_string(k);
      if (string_field(r, "scenario", rw) == scenario && string_field(r, "planner", rw) == planner) row = &r;
    }
    if (!row) {
      if (only_present) {
        ++out.absent;
      } else {
        out.failures.push_back(name + ": missing from the summary (--only-present checks a run of a subset)");
      }
      continue;
    }
    ++out.checked;
    const std::string rw = summary_name + " (" + name + ")";
    const double sr = rate(*row, "success_rate", rw);
    const double cr = rate(*row, "collision_rate", rw);
    const auto bound = [&](const char* key) { return t[key].get<double>(); };
    if (t.contains("min_success_rate") && sr < bound("min_success_rate")) {
      out.failures.push_back(name + ": success rate " + format_double(sr) + " < " + format_double(bound("min_success_rate")));
    }
    if (t.contains("max_success_rate") && sr > bound("max_success_rate")) {
      out.failures.push_back(name + ": success rate " + format_double(sr) + " > " + format_double(bound("max_success_rate")));
    }
    if (t.contains("max_collision_rate") && cr > bound("max_collision_rate")) {
      out.failures.push_back(name + ": collision rate " + format_double(cr) + " > " + format_double(bound("max_collision_rate")));
    }
  }
  if (only_present && out.checked == 0) {
    throw InputError(summary_name + ": no row of " + th_name + " is in the summary (--only-present has nothing to check)");
  }
  return out;
}

}  // namespace porca::bench
