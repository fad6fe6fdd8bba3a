// porca render: draws a trial trace as SVG (viz/render.h); porca replay: one or two traces as
// an animated, self-contained HTML page (viz/replay.h).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "viz/render.h"
#include "viz/replay.h"
#include "viz/video.h"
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
  std::string video;
  viz::VideoOptions video_options;
  bool force = false;
};

void replay(ReplayOptions o) {
  if (o.out.empty() && o.video.empty()) throw InputError("porca replay: give -o PAGE.html, --video FILE.mp4|.gif, or both");
  if (!o.out.empty()) prepare_output_file(o.out, o.force, "-o");
  if (!o.video.empty()) prepare_output_file(o.video, o.force, "--video");
  std::vector<viz::ReplayTrace> traces;
  for (const auto& file : o.traces) traces.push_back({read_json_file(file), file});
  const std::string page = viz::replay_html(traces);
  if (!o.video.empty()) {
    o.video_options.force = o.force;
    const int frames = viz::write_video(page, o.video, o.video_options);
    std::cerr << "porca replay: " << o.video << ": " << frames << " frames at " << o.video_options.fps << " fps\n";
  }
  if (!o.out.empty()) write_file_atomically(o.out, page, o.force ? Replace::kAllowed : Replace::kNever);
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
  y->add_option("-o,--out", p->out, "HTML file to write");
  y->add_option("--video", p->video, "Also (or instead) a video of the replay: FILE.mp4 (H.264) or FILE.gif, "
                                     "rendered by headless chromium and encoded by ffmpeg");
  y->add_option("--fps", p->video_options.fps, "Video frames per second of trial time, in [1, 30] (default 10)");
  y->add_flag("--force", p->force, "Overwrite -o / --video if they exist");
  y->callback([p] { replay(*p); });
}

}  // namespace porca::cli
