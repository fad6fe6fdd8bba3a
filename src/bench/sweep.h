// Parameter sweeps (`porca sweep`): the Cartesian product of planner-parameter values
// (`--param NAME=V1,V2`) and scenario-field values (`--set FIELD=V1,V2`), one `porca bench` run
// per combination in DIR/combo-K (each resumable), gathered into DIR/sweep.json and
// DIR/sweep.csv: one row per combination and planner, Table II's row with the combination's
// values beside it. Every combination is validated before the first trial runs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace porca::bench {

struct SweepConfig {
  std::string scenario;
  std::vector<std::string> planners;    ///< Names; a single one lets --param NAME omit "PLANNER.".
  std::vector<std::string> param_axes;  ///< PLANNER.NAME=V1,V2,...
  std::vector<std::string> set_axes;    ///< FIELD=V1,V2,... (scenario fields)
  std::vector<std::string> fixed;       ///< PLANNER.NAME=VALUE for every combination.
  long long trials = 30;
  int threads = 0;
  std::uint64_t seed = 1;
  std::string out = "runs/sweep";
  bool resume = false;
  bool progress = true;
};

/// Runs (or resumes) the sweep; returns {"scenario", "planners", "axes": [{"name", "kind":
/// "param"|"set", "values"}], "rows": [...]} as written to sweep.json. Throws InputError for bad
/// input before anything is written.
nlohmann::json run_sweep(const SweepConfig& config);

/// sweep.json's rows as CSV: one column per axis, then summary_csv()'s columns.
std::string sweep_csv(const nlohmann::json& sweep);

}  // namespace porca::bench
