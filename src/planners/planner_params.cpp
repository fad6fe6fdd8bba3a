#include "planners/planner_params.h"

#include "core/input_error.h"
#include "core/text_format.h"

namespace porca::planners {

void PlannerParams::add(const std::string& item) {
  require_utf8(item, "--param");  // parameters are written into manifests (JSON)
  const auto eq = item.find('=');
  const auto dot = item.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 >= eq ||
      eq + 1 >= item.size()) {
    throw InputError("--param '" + item + "': expected PLANNER.NAME=VALUE, e.g. reactive.d_near=2");
  }
  values_[item.substr(0, eq)] = item.substr(eq + 1);
}

}  // namespace porca::planners
