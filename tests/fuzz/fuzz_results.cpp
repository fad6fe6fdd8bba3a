// What the result commands read: a summary.json (porca plot, check-regression) and a thresholds
// file; the input is the summary, then after a line "#thresholds" the thresholds.
#include "viz/plot.h"
#include "bench/regression.h"
#include "fuzz_util.h"
#include "core/input_error.h"
#include "core/json_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace porca;
  const std::string all = fuzz::text(data, size);
  const auto cut = all.find("\n#thresholds\n");
  try {
    const auto summary = parse_json_text(all.substr(0, cut), "summary.json");
    const auto thresholds =
        cut == std::string::npos ? summary : parse_json_text(all.substr(cut + 13), "thresholds.json");
    (void)bench::check_regression(summary, "summary.json", thresholds, "thresholds.json");
    viz::plot_summary(summary, "/tmp/porca-fuzz-" + std::to_string(::getpid()) + "-plots", "summary.json");
  } catch (const InputError&) {
  }
  return 0;
}
