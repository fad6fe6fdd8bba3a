// porca: autonomous driving among many pedestrians (PORCA, Luo et al. 2018), reproduced.
// One subcommand per job; `porca --help` lists them.
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.h"
#include "sim/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"porca: PORCA crowd models, a Box2D crowd world, planners and benchmarks"};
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
