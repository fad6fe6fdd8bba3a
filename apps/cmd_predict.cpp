// porca predict: the motion models' prediction accuracy on real trajectories (Table I).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "data/predict.h"
#include "data/trajectories.h"
#include "commands.h"
#include "core/output_file.h"
#include "sim/crowd_file.h"
#include "core/input_error.h"

namespace porca::cli {

namespace {

struct PredictOptions {
  std::vector<std::string> data;
  std::string format = "auto";
  data::VciSource vci;
  std::string models = "const-vel,pref-vel,orca,porca";
  double threshold = 0.4;
  std::string out;  ///< Empty: print only.
  bool force = false;
  int threads = 0;
  double radius = 0.2;
  double time_horizon = 3.0;
};

void run_predict(const PredictOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  namespace fs = std::filesystem;
  fs::path csv;
  if (!o.out.empty()) {
    if (fs::path(o.out).extension() != ".json") {
      throw InputError("--out " + o.out + ": expected a .json file (the CSV is written beside it with .csv)");
    }
    csv = fs::path(o.out).replace_extension(".csv");
    prepare_output_file(o.out, o.force, "--out");
    prepare_output_file(csv.string(), o.force, "--out (its CSV)");
  }
  data::PredictParams p;
  p.threshold = o.threshold;
  p.threads = o.threads;
  p.radius = o.radius;
  p.time_horizon = o.time_horizon;
  p.models.clear();
  std::stringstream ms(o.models);
  std::string m;
  while (std::getline(ms, m, ',')) {
    if (!m.empty()) p.models.push_back(m);
  }
  if (p.models.empty()) throw InputError("--models: no model given");
  // Load everything first: bad data fails before any output is written.
  std::vector<data::Dataset> sets;
  for (const auto& d : o.data) sets.push_back(data::load_dataset(d, o.format, o.vci));
  nlohmann::json result;
  result["threshold"] = o.threshold;
  result["datasets"] = nlohmann::json::array();
  long long windows = 0;
  for (const auto& d : sets) {
    auto r = data::evaluate_dataset(d, p);
    windows += r["windows"].get<long long>();
    std::cerr << "porca predict: " << d.name << ": " << r["windows"] << " windows\n";
    result["datasets"].push_back(std::move(r));
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result["wall_time_s"] = s;
  if (o.out.empty()) {  // no file asked for: the whole result on stdout
    std::cout << result.dump() << "\n";
    return;
  }
  write_file_atomically(o.out, result.dump(2) + "\n", o.force ? Replace::kAllowed : Replace::kNever);
  write_file_atomically(csv.string(), data::predict_csv(result), o.force ? Replace::kAllowed : Replace::kNever);
  nlohmann::json line = {{"datasets", sets.size()}, {"windows", windows}, {"models", p.models}, {"wall_time_s", s}, {"out", o.out}};
  std::cout << line.dump() << "\n";
}

}  // namespace

void add_predict_commands(CLI::App& app) {
  auto o = std::make_shared<PredictOptions>();
  CLI::App* p = app.add_subcommand("predict", "Prediction accuracy of the motion models on real trajectories (Table I)");
  p->add_option("--data", o->data, "A data set: a directory (every track file under it) or a file; repeatable")->required();
  p->add_option("--format", o->format, "auto | ethucy | obsmat | vci");
  p->add_option("--dataset", o->vci.dataset, "vci: dut | citr (default auto: DUT if the path says 'dut', else CITR)");
  p->add_option("--fps", o->vci.fps, "vci: the recording's frames per second (default: the data set's)");
  p->add_option("--models", o->models, "Comma-separated models (default all four)");
  p->add_option("--threshold", o->threshold, "Success: mean error below this (m)")->check(CLI::PositiveNumber);
  p->add_option("--out", o->out, "JSON output (.json); the CSV goes beside it (default: print the JSON, write nothing)");
  p->add_flag("--force", o->force, "Overwrite --out and its CSV if they exist");
  p->add_option("--radius", o->radius, "Pedestrian radius in ORCA/PORCA, m (default 0.2)")->check(CLI::Range(0.01, 2.0));
  p->add_option("--time-horizon", o->time_horizon, "ORCA/PORCA horizon, s (default 3)")->check(CLI::Range(0.1, 30.0));
  p->add_option("--threads", o->threads, "OpenMP threads (default: every core)")->check(CLI::Range(0, 1024));
  p->callback([o] { run_predict(*o); });
}

}  // namespace porca::cli
