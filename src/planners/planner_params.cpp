#include "planners/planner_params.h"

#include <algorithm>

#include "sim/input_error.h"
#include "sim/text_format.h"

namespace porca::planners {

void PlannerParams::add(const std::string& item) {
  const auto eq = item.find('=');
  const auto dot = item.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 >= eq ||
      eq + 1 >= item.size()) {
    throw InputError("--param '" + item + "': expected PLANNER.NAME=VALUE, e.g. reactive.d_near=2");
  }
  values_[item.substr(0, eq)] = item.substr(eq + 1);
}

double PlannerParams::number(const std::string& planner, const std::string& name, double fallback,
                             double lo, double hi) const {
  const std::string key = planner + "." + name;
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const auto x = parse_double(it->second);
  if (!x || *x < lo || *x > hi) {
    throw InputError("--param " + key + "=" + it->second + ": expected a number in [" +
                     format_double(lo) + ", " + format_double(hi) + "]");
  }
  return *x;
}

long long PlannerParams::integer(const std::string& planner, const std::string& name,
                                 long long fallback, long long lo, long long hi) const {
  const std::string key = planner + "." + name;
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const auto x = parse_integer(it->second);
  if (!x || *x < lo || *x > hi) {
    throw InputError("--param " + key + "=" + it->second + ": expected an integer in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return *x;
}

std::string PlannerParams::choice(const std::string& planner, const std::string& name,
                                  const std::string& fallback,
                                  const std::vector<std::string>& choices) const {
  const std::string key = planner + "." + name;
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  if (std::find(choices.begin(), choices.end(), it->second) == choices.end()) {
    std::string allowed;
    for (const auto& c : choices) allowed += (allowed.empty() ? "" : " | ") + c;
    throw InputError("--param " + key + "=" + it->second + ": expected one of " + allowed);
  }
  return it->second;
}

}  // namespace porca::planners
