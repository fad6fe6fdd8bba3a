// The subcommands of the `porca` CLI. Each add_* registers its subcommands on the app; their
// callbacks throw porca::InputError for bad input, which main turns into one line and exit 2.
#pragma once

#include <CLI/CLI.hpp>

namespace porca::cli {

/// Thrown by a command that has already printed its messages and wants this exit status.
struct ExitCode {
  int status;
};

void add_crowd_commands(CLI::App& app);   // crowd, crowd-bench
void add_run_commands(CLI::App& app);     // run, validate, list
void add_render_commands(CLI::App& app);  // render
void add_path_commands(CLI::App& app);    // path
void add_despot_bench_commands(CLI::App& app);  // despot-bench
void add_bench_commands(CLI::App& app);  // bench, sweep, plot, check-regression
void add_predict_commands(CLI::App& app);  // predict
void add_belief_commands(CLI::App& app);   // belief-eval
void add_planner_bench_commands(CLI::App& app);  // planner-bench
void add_import_commands(CLI::App& app);  // import
void add_docs_commands(CLI::App& app);    // schema, docs

}  // namespace porca::cli
