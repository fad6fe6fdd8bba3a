#include "bench/absent_planner.h"

#include <algorithm>
#include <deque>

#include "core/input_error.h"
#include "planners/registry.h"

namespace porca::bench {

namespace {

class AbsentPlanner final : public sim::Planner {
 public:
  explicit AbsentPlanner(std::string name) : name_(std::move(name)) {}
  std::string_view name() const override { return name_; }
  sim::Command decide(const sim::Observation&, Rng&) override {
    throw InputError("planner '" + name_ + "' ran in the shards but this program does not know it (a planner a "
                     "Python program or another build added): the trials the shards lack cannot run here; merge "
                     "with the program that defines it (porca.merge in Python)");
  }

 private:
  std::string name_;
};

std::deque<planners::PlannerSpec>& stand_ins() {
  static auto* specs = new std::deque<planners::PlannerSpec>;  // the registry keeps pointers
  return *specs;
}

}  // namespace

void enter_absent_planners(const std::vector<std::string>& names, const std::vector<std::string>& params) {
  const auto known = planners::planner_names();
  planners::PlannerParams given;  // the shards' --param items, parsed as a run parses them
  for (const auto& item : params) given.add(item);
  for (const auto& name : names) {
    if (name == "all" || name == "paper" || std::find(known.begin(), known.end(), name) != known.end()) continue;
    planners::PlannerSpec& spec = stand_ins().emplace_back();
    spec.name = name;
    spec.summary = "a planner of the program that ran these shards (not known here)";
    for (const auto& [key, value] : given.values()) {
      if (key.substr(0, key.find('.')) != name) continue;
      core::FieldSpec f;
      f.name = key.substr(key.find('.') + 1);
      f.kind = core::FieldKind::kText;
      spec.params.push_back(std::move(f));
    }
    spec.configure = [name](const planners::PlannerParams&, const planners::ScenarioContext&) {
      planners::ConfiguredPlanner c;
      c.make = [name] { return std::make_unique<AbsentPlanner>(name); };
      c.number = [name](const std::string& param) -> double {
        throw InputError("planner '" + name + "' is not known to this program: no value of '" + param + "'");
      };
      return c;
    };
    planners::add_planner(spec);
  }
}

}  // namespace porca::bench
