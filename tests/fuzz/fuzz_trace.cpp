// Traces as `porca render` and `porca replay` read them.
#include "viz/render.h"
#include "viz/replay.h"
#include "fuzz_util.h"
#include "core/input_error.h"
#include "core/json_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace porca;
  try {
    const auto trace = parse_json_text(fuzz::text(data, size), "trace.json");
    try {
      (void)viz::render_trace_svg(trace, {}, nullptr, "trace.json");
    } catch (const InputError&) {
    }
    (void)viz::replay_html({{trace, "trace.json"}});
  } catch (const InputError&) {
  }
  return 0;
}
