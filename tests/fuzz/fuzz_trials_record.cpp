// trials.jsonl lines as bench --resume and porca merge read them: each line either is not a
// record (dropped, or refused by merge) or is one that belongs to the plan, or is refused by
// BenchPlan::check_record with an InputError. Any other way out is a finding.
#include <cstdlib>
#include <sstream>
#include <string>

#include "bench/plan.h"
#include "bench/store.h"
#include "core/input_error.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace porca;
  static const bench::BenchPlan plan = [] {
    bench::BenchConfig c;
    c.scenarios = {std::string(PORCA_SOURCE_DIR) + "/scenarios/oncoming_crowd.json"};
    c.planners = {"const-speed", "reactive"};
    c.trials = 3;
    return bench::BenchPlan(c);
  }();
  std::istringstream in(fuzz::text(data, size));
  std::string line;
  long long n = 0;
  while (std::getline(in, line)) {
    const auto record = bench::read_trial_record(line);
    if (!record) continue;
    try {
      plan.check_record(record->first, record->second, "trials.jsonl:" + std::to_string(++n));
    } catch (const InputError&) {
    }
  }
  return 0;
}
