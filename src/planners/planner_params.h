// Planner parameters as the CLI gives them: `--param PLANNER.NAME=VALUE` (e.g.
// `--param reactive.d_near=2.5`). Each planner reads its own through its table
// (planner_spec.h: default, range, meaning); a name no planner reads is an error (a typo must not
// silently run the defaults).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace porca::planners {

class PlannerParams {
 public:
  /// Parses "planner.name=value"; throws InputError on a malformed item.
  void add(const std::string& item);
  void set(const std::string& key, const std::string& value) { values_[key] = value; }
  bool has(const std::string& key) const { return values_.count(key) > 0; }

  const std::map<std::string, std::string>& values() const { return values_; }

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace porca::planners
