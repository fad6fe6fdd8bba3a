// porca render: draws a trial trace as SVG (viz/render.h); porca replay: one or two traces as
// an animated, self-contained HTML page (viz/replay.h).
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "viz/render.h"
#include "viz/replay.h"
#include "commands.h"
#include "core/output_file.h"
#include "sim/crowd_file.h"
#include "core/json_reader.h"

namespace porca::cli {

namespace {

struct RenderOptions {
  std::string trace;
  std::string out;
  std::string path;
  viz::RenderStyle style;
  bool force = false;
};

void render(const RenderOptions& o) {
  prepare_output_file(o.out, o.force, "-o");
  const auto trace = read_json_file(o.trace);
  nlohmann::json overlay;
  if (!o.path.empty()) overlay = read_json_file(o.path);
  write_file_atomically(o.out, viz::render_trace_svg(trace, o.style, o.path.empty() ? nullptr : &overlay, o.trace),
                        o.force ? Replace::kAllowed : Replace::kNever);
}

struct ReplayOptions {
  std::vector<std::string> traces;
  std::string out;
  bool force = false;
};

void replay(const ReplayOptions& o) {
  prepare_output_file(o.out, o.force, "-o");
  std::vector<viz::ReplayTrace> traces;
  for (const auto& file : o.traces) traces.push_back({read_json_file(file), file});
  write_file_atomically(o.out, viz::replay_html(traces), o.force ? Replace::kAllowed : Replace::kNever);
}

}  // namespace

void add_render_commands(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* r = app.add_subcommand("render", "Draw a trial trace (porca run --trace) as SVG");
  r->add_option("trace", o->trace, "Trace JSON written by porca run --trace")->required();
  r->add_option("-o,--out", o->out, "SVG file to write")->required();
  r->add_option("--path", o->path, "Overlay a path file (porca path --out)");
  r->add_flag("--force", o->force, "Overwrite -o if it exists");
  r->add_option("--interval", o->style.interval, "Seconds between drawn vehicle footprints")
      ->check(CLI::Range(0.01, 3600.0));
  r->callback([o] { render(*o); });

  auto p = std::make_shared<ReplayOptions>();
  CLI::App* y = app.add_subcommand(
      "replay", "Play one or two trial traces (porca run --trace) in a self-contained HTML page");
  y->add_option("traces", p->traces, "One trace, or two to compare on one time line")
      ->required()
      ->expected(1, 2);
  y->add_option("-o,--out", p->out, "HTML file to write")->required();
  y->add_flag("--force", p->force, "Overwrite -o if it exists");
  y->callback([p] { replay(*p); });
}

}  // namespace porca::cli
