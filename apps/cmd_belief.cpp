// porca belief-eval: how well the POMDP planners' intention belief infers hidden goals.
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "bench/belief_eval.h"
#include "commands.h"
#include "core/output_file.h"
#include "sim/crowd_file.h"
#include "core/input_error.h"

namespace porca::cli {

void add_belief_commands(CLI::App& app) {
  auto c = std::make_shared<bench::BeliefEvalConfig>();
  auto out = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  CLI::App* b = app.add_subcommand(
      "belief-eval", "Probability the intention belief gives the true goals after 1, 2, 4 s (both likelihoods), and the adaptive belief the true behaviour");
  b->add_option("--scenario", c->scenario, "Scenario name or file")->required();
  b->add_option("--trials", c->trials, "Trials (default 300)");
  b->add_option("--seed", c->seed, "Base seed (default 1)");
  b->add_option("--horizons", c->horizons, "Seconds since the start, comma-separated (default 1,2,4)")->delimiter(',');
  b->add_option("--model", c->model, "The planner's motion model for the model likelihood (default porca)");
  b->add_option("--sigma", c->sigma, "Likelihood spread, m/s (default 0.5)");
  b->add_option("--sigma-floor", c->sigma_floor,
                "The adaptive belief's spread floor for slow predictions, (0, 1] (default: pomdp-adaptive's 0.2)");
  b->add_option("--threads", c->threads, "Threads across trials (default: every core)");
  b->add_option("--set", c->set, "Scenario field FIELD=VALUE, as porca bench --set (e.g. crowd.model=social-force)");
  b->add_option("--out", *out, "Also write the JSON here");
  b->add_flag("--force", *force, "Overwrite --out if it exists");
  b->callback([c, out, force] {
    if (!out->empty()) prepare_output_file(*out, *force, "--out");
    const auto result = bench::evaluate_belief(*c);
    if (!out->empty()) write_file_atomically(*out, result.dump(2) + "\n", *force ? Replace::kAllowed : Replace::kNever);
    std::cout << result.dump() << "\n";
  });
}

}  // namespace porca::cli
