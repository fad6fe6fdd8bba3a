// The agents CSV of `porca crowd`, then one crowd step of what it accepts.
#include <memory>
#include "fuzz_util.h"

#include "models/porca.h"
#include "models/motion_model.h"
#include "sim/crowd_file.h"
#include "core/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace porca;
  try {
    const auto specs = read_agents_csv(fuzz::scratch_file("agents.csv", data, size));
    if (specs.size() > 300) return 0;
    std::vector<models::Agent> agents;
    for (const auto& s : specs) agents.push_back(s.agent);
    const auto model = std::make_unique<models::Porca>();
    models::ModelWorkspace ws;
    models::step_crowd(*model, agents, nullptr, {}, 0.1, ws);
  } catch (const InputError&) {
  }
  return 0;
}
