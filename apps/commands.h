// The subcommands of the `porca` CLI. Each add_* registers its subcommands on the app; their
// callbacks throw porca::InputError for bad input, which main turns into one line and exit 2.
#pragma once

#include <CLI/CLI.hpp>

namespace porca::cli {

void add_crowd_commands(CLI::App& app);  // crowd, crowd-bench

}  // namespace porca::cli
