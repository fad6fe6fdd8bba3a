// `--param PLANNER.NAME=VALUE` and `--set FIELD=VALUE` strings as bench, run and sweep read them:
// each line of the input is one item; bad ones must be InputError, good ones configure a planner
// or load the scenario with the setting.
#include <sstream>
#include <string>

#include "core/input_error.h"
#include "fuzz_util.h"
#include "planners/planner_params.h"
#include "planners/registry.h"
#include "planners/trial_setup.h"
#include "sim/scenario.h"
#include "sim/scenario_settings.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace porca;
  static const std::string file = std::string(PORCA_SOURCE_DIR) + "/scenarios/oncoming_crowd.json";
  static const planners::ScenarioContext context(sim::load_scenario(file));
  std::istringstream in(fuzz::text(data, size));
  std::string item;
  planners::PlannerParams params;
  std::vector<sim::ScenarioSetting> settings;
  while (std::getline(in, item)) {
    try {
      if (item.rfind("set ", 0) == 0) {
        settings.push_back(sim::parse_setting(item.substr(4), "--set"));
      } else {
        params.add(item);
      }
    } catch (const InputError&) {
    }
  }
  try {
    planners::validate_params(params);
    for (const auto& name : planners::planner_names()) (void)planners::configure_planner(name, context, params);
  } catch (const InputError&) {
  }
  try {
    if (!settings.empty()) (void)sim::load_scenario(file, settings);
  } catch (const InputError&) {
  }
  return 0;
}
