// porca import: a recorded clip as a scenario file (docs/IMPORT.md).
#include <iostream>
#include <memory>
#include <optional>

#include "data/import.h"
#include "commands.h"
#include "core/output_file.h"
#include "core/text_format.h"
#include "sim/crowd_file.h"

namespace porca::cli {

void add_import_commands(CLI::App& app) {
  struct Options {
    data::ImportConfig config;
    long long vehicle = -1;
    double start = -1.0, duration = -1.0, fps = 0.0;
    std::string out;
    bool force = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand("import", "Turn a recorded clip with a vehicle into a scenario file (replayed or reactive crowd)");
  c->add_option("--data", o->config.data, "Pedestrian file (vci: *_traj_ped_filtered.csv, its _veh_ sibling beside it)")->required();
  c->add_option("--format", o->config.format, "vci | ethucy | obsmat (only vci files carry vehicles)")->required();
  auto* veh = c->add_option("--vehicle", o->vehicle, "Recorded vehicle id (default: the one that travels farthest)")
                  ->check(CLI::NonNegativeNumber);
  auto* start = c->add_option("--start", o->start, "Window start, s from the clip's first frame (default: the vehicle's first)")
                    ->check(CLI::NonNegativeNumber);
  auto* duration = c->add_option("--duration", o->duration, "Window length, s (default: to the vehicle's last sample)")
                       ->check(CLI::PositiveNumber);
  c->add_option("--dataset", o->config.vci.dataset,
                 "vci: dut | citr (frame rate and vehicle size differ; default auto: DUT if the path says 'dut', "
                 "else CITR, and the choice is printed)");
  auto* fps = c->add_option("--fps", o->fps, "vci: the recording's frames per second (default: the data set's, "
                                             "23.976 DUT, 29.97 CITR)");
  c->add_option("--crowd", o->config.crowd, "replay (recorded tracks) | reactive (recorded starts and ends, a model between)")->required();
  c->add_option("--model", o->config.model, "Reactive crowd's model: porca | orca | social-force (default porca)");
  c->add_option("--name", o->config.name, "Scenario name (default CLIP_vID_CROWD)");
  c->add_option("--out", o->out, "Scenario file to write")->required();
  c->add_flag("--force", o->force, "Overwrite --out if it exists");
  c->callback([o, veh, start, duration, fps] {
    data::ImportConfig cfg = o->config;
    if (*fps) cfg.vci.fps = o->fps;
    if (*veh) cfg.vehicle = o->vehicle;
    if (*start) cfg.start = o->start;
    if (*duration) cfg.duration = o->duration;
    prepare_output_file(o->out, o->force, "--out");
    const auto scenario = data::import_scenario(cfg);
    write_file_atomically(o->out, scenario.dump() + "\n", o->force ? Replace::kAllowed : Replace::kNever);
    const auto& src = scenario["recording"]["source"];
    std::cerr << "porca import: " << o->out << ": " << src["people"] << " people (" << src["dropped_people"]
              << " dropped), " << scenario["recording"]["vehicles"].size() << " other moving vehicles, human drive "
              << scenario["recording"]["human_travel_time_s"].get<double>() << " s\n";
    if (src.contains("dataset")) {
      std::cerr << "porca import: read as " << (src["dataset"] == "dut" ? "DUT" : "CITR") << " ("
                << format_double(src["fps"].get<double>()) << " fps, from " << src["dataset_from"].get<std::string>()
                << "; --dataset dut|citr and --fps to change)\n";
    }
  });
}

}  // namespace porca::cli
