// The test build's list entries: one line per extension, as the tree's lists have one
// (src/planners/registry.cpp, src/sim/model_specs.cpp, src/sim/metrics.cpp). Linked into the
// porca_toys binary only; the entries are made before main() runs.
#include "planners/registry.h"
#include "toys.h"

namespace {

[[maybe_unused]] const bool kEntered = [] {
  porca::planners::add_planner(porca::toys::toy_planner_spec());
  porca::sim::add_model(porca::toys::toy_model_spec());
  porca::sim::add_metric(porca::toys::toy_metric_spec());
  return true;
}();

}  // namespace
