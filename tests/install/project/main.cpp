// An outside program on porca's installed libraries: one trial of a scenario file by a planner
// from the registry, its record printed as one JSON line.
#include <iostream>

#include "planners/registry.h"
#include "planners/trial_setup.h"
#include "sim/scenario.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: consumer SCENARIO.json PLANNER\n";
    return 2;
  }
  const auto scenario = porca::sim::load_scenario(argv[1]);
  const porca::planners::ScenarioContext context(scenario);
  const auto result = porca::planners::run_named_trial(context, argv[2], {}, 7);
  std::cout << result.to_json(false).dump() << "\n";
  return result.reached_goal ? 0 : 1;
}
