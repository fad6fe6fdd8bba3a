// Traces as `porca render` and `porca replay` read them.
#include "bench/render.h"
#include "bench/replay.h"
#include "fuzz_util.h"
#include "core/input_error.h"
#include "core/json_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace porca;
  try {
    const auto trace = parse_json_text(fuzz::text(data, size), "trace.json");
    try {
      (void)bench::render_trace_svg(trace, {}, nullptr, "trace.json");
    } catch (const InputError&) {
    }
    (void)bench::replay_html({{trace, "trace.json"}});
  } catch (const InputError&) {
  }
  return 0;
}
