// porca: autonomous driving among many pedestrians (PORCA, Luo et al. 2018), reproduced.
// One subcommand per job; `porca --help` lists them.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>

#include "commands.h"
#include "core/input_error.h"
#include "core/version.h"

namespace {

/// Checks every command's numbers beyond what each option states: floating-point values must be
/// finite (CLI11 reads "nan" and "inf" as doubles, and a range check lets NaN through), and
/// unsigned ones must not be negative (CLI11 would wrap "-1" to 2^64 - 1).
void harden(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        const double x = std::strtod(begin, &end);
        if (end == begin || !std::isfinite(x)) return "value " + text + " is not a finite number";
        return {};
      },
      "FINITE");
  const CLI::Validator unsigned_number(
      [](std::string& text) -> std::string {
        if (text.find('-') != std::string::npos) return "value " + text + " is negative; expected a number >= 0";
        return {};
      },
      "NONNEGATIVE");
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    if (type.find("FLOAT") != std::string::npos) opt->check(finite);
    if (type.find("UINT") != std::string::npos) opt->check(unsigned_number);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) harden(*sub);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"porca: PORCA crowd models, a Box2D crowd world, planners and benchmarks"};
  app.set_version_flag("--version", std::string("porca ") + porca::core::build_version());
  app.require_subcommand(1);
  app.fallthrough(false);
  porca::cli::add_crowd_commands(app);
  porca::cli::add_run_commands(app);
  porca::cli::add_render_commands(app);
  porca::cli::add_path_commands(app);
  porca::cli::add_despot_bench_commands(app);
  porca::cli::add_bench_commands(app);
  porca::cli::add_predict_commands(app);
  porca::cli::add_belief_commands(app);
  porca::cli::add_planner_bench_commands(app);
  porca::cli::add_import_commands(app);
  porca::cli::add_docs_commands(app);
  harden(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "porca: error: " << e.what() << "\n";
    return 2;
  } catch (const porca::cli::ExitCode& e) {
    return e.status;
  } catch (const porca::InputError& e) {
    std::cerr << "porca: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "porca: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
