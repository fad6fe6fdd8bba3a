#include "sim/model_spec.h"
#include "data/predict.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/stats.h"
#include "models/preferred_velocity.h"
#include "models/vehicle_footprint.h"
#include "core/input_error.h"
#include "core/text_format.h"

namespace porca::data {

namespace {

struct Sample {
  long long frame;
  std::size_t row;  ///< Index into the track's raw rows.
  int run;          ///< Contiguous run id within the track.
};

/// The track's samples from its own first frame every `step` frames, split into runs where a
/// sample frame has no row.
std::vector<Sample> subsample(const Track& t, long long step) {
  std::vector<Sample> out;
  if (t.frames.empty()) return out;
  const long long first = t.frames.front();
  int run = 0;
  long long expected = first;
  std::size_t r = 0;
  while (r < t.frames.size()) {
    const long long f = t.frames[r];
    if ((f - first) % step != 0) {
      ++r;
      continue;
    }
    if (f != expected) ++run;  // a gap
    out.push_back({f, r, run});
    expected = f + step;
    ++r;
  }
  return out;
}

/// The index of exactly `frame` in increasing `frames`, or -1.
long long index_of(const std::vector<long long>& frames, long long frame) {
  const auto it = std::lower_bound(frames.begin(), frames.end(), frame);
  if (it == frames.end() || *it != frame) return -1;
  return it - frames.begin();
}
long long row_at(const Track& t, long long frame) { return index_of(t.frames, frame); }

/// Velocity at a row: the file's, or the displacement over one sample step.
Vec2 velocity_at(const Track& t, std::size_t row, long long step, double dt) {
  if (t.has_velocity) return t.velocity[row];
  const long long prev = row_at(t, t.frames[row] - step);
  if (prev >= 0) return (t.position[row] - t.position[static_cast<std::size_t>(prev)]) / dt;
  const long long next = row_at(t, t.frames[row] + step);
  if (next >= 0) return (t.position[static_cast<std::size_t>(next)] - t.position[row]) / dt;
  return Vec2::Zero();
}

struct Window {
  std::size_t clip, track, k;  ///< k: index into the track's samples.
  bool first, moving, near_vehicle;
};

struct Outcome {
  double ade = 0.0, fde = 0.0;
};

models::VehicleAgent vehicle_at(const Clip& c, const VehicleTrack& v, std::size_t row) {
  models::VehicleAgent a;
  const Vec2 axis(std::cos(v.heading[row]), std::sin(v.heading[row]));
  a.position = v.position[row] - c.vehicle_rear_offset * axis;
  a.heading = v.heading[row];
  a.velocity = v.speed[row] * axis;
  a.length = c.vehicle_length;
  a.width = c.vehicle_width;
  return a;
}

long long vehicle_row_at_or_before(const VehicleTrack& v, long long frame) {
  const auto it = std::upper_bound(v.frames.begin(), v.frames.end(), frame);
  if (it == v.frames.begin()) return -1;
  return (it - v.frames.begin()) - 1;
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> clip_windows(const Clip& clip) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t t = 0; t < clip.pedestrians.size(); ++t) {
    const auto s = subsample(clip.pedestrians[t], clip.sample_step);
    for (std::size_t k = static_cast<std::size_t>(clip.past); k + static_cast<std::size_t>(clip.future) < s.size(); ++k) {
      if (s[k - static_cast<std::size_t>(clip.past)].run == s[k + static_cast<std::size_t>(clip.future)].run) {
        out.emplace_back(t, k);
      }
    }
  }
  return out;
}

namespace {

void check_models(const std::vector<std::string>& models) {
  for (const auto& m : models) (void)sim::model_spec(m, "--models");
}

/// Every clip's prediction windows, with their splits (first of its track, moving, near a moving
/// vehicle); `samples` gets each track's samples.
std::vector<Window> find_windows(const Dataset& data, const PredictParams& params,
                                 std::vector<std::vector<std::vector<Sample>>>& samples) {
  std::vector<Window> windows;
  for (std::size_t c = 0; c < data.clips.size(); ++c) {
    const Clip& clip = data.clips[c];
    for (const auto& t : clip.pedestrians) samples[c].push_back(subsample(t, clip.sample_step));
    std::size_t last_track = static_cast<std::size_t>(-1);
    for (const auto& [t, k] : clip_windows(clip)) {
      const Track& tr = clip.pedestrians[t];
      const auto& s = samples[c][t];
      const Vec2 p = tr.position[s[k].row], q = tr.position[s[k - 1].row];
      Window w{c, t, k, t != last_track, (p - q).norm() / clip.sample_dt >= params.moving_speed, false};
      last_track = t;
      for (const auto& v : clip.vehicles) {
        if (v.parked) continue;
        const long long r = index_of(v.frames, s[k].frame);
        if (r < 0 || std::fabs(v.speed[static_cast<std::size_t>(r)]) < params.moving_speed) continue;
        if (models::distance_to_footprint(vehicle_at(clip, v, static_cast<std::size_t>(r)), p) <= params.near_vehicle) {
          w.near_vehicle = true;
        }
      }
      windows.push_back(w);
    }
  }
  return windows;
}

/// Success rate (ADE below the threshold, Wilson interval), ADE and FDE per model over the
/// windows `keep` accepts.
template <class Keep>
nlohmann::json summarize_windows(const std::vector<std::vector<Outcome>>& outcome, const std::vector<Window>& windows,
                                 const PredictParams& params, Keep keep) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t m = 0; m < params.models.size(); ++m) {
    long long n = 0, ok = 0;
    double ade = 0.0, fde = 0.0;
    for (std::size_t wi = 0; wi < windows.size(); ++wi) {
      if (!keep(windows[wi])) continue;
      ++n;
      ok += outcome[m][wi].ade < params.threshold;
      ade += outcome[m][wi].ade;
      fde += outcome[m][wi].fde;
    }
    const auto ci = core::wilson_interval(ok, n);
    out[params.models[m]] = {
        {"windows", n},
        {"success_rate", n ? nlohmann::json(static_cast<double>(ok) / static_cast<double>(n)) : nlohmann::json(nullptr)},
        {"success_ci95", {ci[0], ci[1]}},
        {"ade", n ? nlohmann::json(ade / static_cast<double>(n)) : nlohmann::json(nullptr)},
        {"fde", n ? nlohmann::json(fde / static_cast<double>(n)) : nlohmann::json(nullptr)}};
  }
  return out;
}

/// Const-Vel: the last displacement, repeated.
std::vector<Vec2> extrapolate_const_vel(const Vec2& p0, const Vec2& last, std::size_t H) {
  std::vector<Vec2> pred(H);
  for (std::size_t j = 0; j < H; ++j) pred[j] = p0 + static_cast<double>(j + 1) * last;
  return pred;
}

/// Pref-Vel: straight to the track's end at the last displacement's length per step.
std::vector<Vec2> extrapolate_pref_vel(const Vec2& p0, const Vec2& last, const Vec2& goal, std::size_t H) {
  std::vector<Vec2> pred(H);
  const double step = last.norm();
  Vec2 p = p0;
  for (std::size_t j = 0; j < H; ++j) {
    const Vec2 g = goal - p;
    const double d = g.norm();
    p = d <= step ? goal : Vec2(p + step * g / d);
    pred[j] = p;
  }
  return pred;
}

/// The clip's parked vehicles at frame f0, as rectangles (obstacles to the crowd models).
std::vector<models::Polygon> parked_vehicles(const Clip& clip, long long f0) {
  std::vector<models::Polygon> parked;
  for (const auto& v : clip.vehicles) {
    if (!v.parked) continue;
    const long long r = vehicle_row_at_or_before(v, f0);
    if (r < 0) continue;
    const auto va = vehicle_at(clip, v, static_cast<std::size_t>(r));
    const Vec2 ax(std::cos(va.heading), std::sin(va.heading)), sd(-ax.y(), ax.x());
    const double hl = 0.5 * va.length, hw = 0.5 * va.width;
    parked.push_back({va.position - hl * ax - hw * sd, va.position + hl * ax - hw * sd,
                      va.position + hl * ax + hw * sd, va.position - hl * ax + hw * sd});
  }
  return parked;
}

/// The moving vehicles present at frame `frame`, each at its last row up to it.
void moving_vehicles(const Clip& clip, long long frame, std::vector<models::VehicleAgent>& out) {
  out.clear();
  for (const auto& v : clip.vehicles) {
    if (v.parked) continue;
    if (frame < v.frames.front() || frame > v.frames.back()) continue;
    const long long r = vehicle_row_at_or_before(v, frame);
    if (r >= 0) out.push_back(vehicle_at(clip, v, static_cast<std::size_t>(r)));
  }
}

/// Per-thread memory of simulate().
struct Scratch {
  models::ModelWorkspace ws;
  std::vector<models::Agent> agents;
  std::vector<Vec2> goals;
  std::vector<double> pref;
  std::vector<models::VehicleAgent> vehicles;
};

/// A crowd model's prediction of the window's person: everyone present at the start frame walks
/// to their track's end for H steps, among the clip's vehicles (parked ones as obstacles).
std::vector<Vec2> simulate(const models::MotionModel& model, const Clip& clip, const Window& w,
                           const std::vector<Sample>& s, const PredictParams& params, Scratch& x) {
  const Track& tr = clip.pedestrians[w.track];
  const std::size_t H = static_cast<std::size_t>(clip.future);
  const double dt = clip.sample_dt;
  const Vec2 last = tr.position[s[w.k].row] - tr.position[s[w.k - 1].row];
  const long long f0 = s[w.k].frame;
  x.agents.clear();
  x.goals.clear();
  x.pref.clear();
  std::size_t target = 0;
  for (std::size_t o = 0; o < clip.pedestrians.size(); ++o) {
    const Track& other = clip.pedestrians[o];
    const long long r = o == w.track ? static_cast<long long>(s[w.k].row) : row_at(other, f0);
    if (r < 0) continue;
    if (o == w.track) target = x.agents.size();
    models::Agent a;
    a.position = other.position[static_cast<std::size_t>(r)];
    a.velocity = o == w.track && !tr.has_velocity ? Vec2(last / dt)
                                                  : velocity_at(other, static_cast<std::size_t>(r), clip.sample_step, dt);
    a.radius = params.radius;
    const double speed = a.velocity.norm();
    a.max_speed = std::max(params.min_max_speed, params.max_speed_factor * speed);
    x.agents.push_back(a);
    x.goals.push_back(other.position.back());
    x.pref.push_back(speed);
  }
  const std::vector<models::Polygon> parked = parked_vehicles(clip, f0);
  const models::ObstacleSet obstacles(parked);
  std::vector<Vec2> pred(H);
  for (std::size_t j = 0; j < H; ++j) {
    moving_vehicles(clip, f0 + static_cast<long long>(j) * clip.sample_step, x.vehicles);
    for (std::size_t a = 0; a < x.agents.size(); ++a) {
      x.agents[a].pref_velocity = models::preferred_velocity_toward(x.agents[a].position, x.goals[a], x.pref[a], dt);
    }
    models::step_crowd(model, x.agents, parked.empty() ? nullptr : &obstacles, x.vehicles, dt, x.ws);
    pred[j] = x.agents[target].position;
  }
  return pred;
}

}  // namespace

nlohmann::json evaluate_dataset(const Dataset& data, const PredictParams& params) {
  check_models(params.models);
  std::vector<std::vector<std::vector<Sample>>> samples(data.clips.size());
  const std::vector<Window> windows = find_windows(data, params, samples);
  const bool has_vehicles =
      std::any_of(data.clips.begin(), data.clips.end(), [](const Clip& c) { return !c.vehicles.empty(); });

  const std::size_t nm = params.models.size();
  std::vector<std::vector<Outcome>> outcome(nm, std::vector<Outcome>(windows.size()));
  std::vector<std::unique_ptr<models::MotionModel>> sims(nm);
  // The paper's pedestrian values (docs/TABLE1.md): each model's defaults but ORCA's horizon.
  const nlohmann::json mp = {{"time_horizon", params.time_horizon}};
  for (std::size_t m = 0; m < nm; ++m) {
    // Const-Vel and Pref-Vel extrapolate the track itself (below); the others simulate everyone.
    if (params.models[m] != "const-vel" && params.models[m] != "pref-vel") {
      sims[m] = sim::make_model(params.models[m], mp, "--time-horizon");
    }
  }
  const int threads = params.threads > 0 ? params.threads : omp_get_max_threads();

#pragma omp parallel num_threads(threads)
  {
    Scratch scratch;
#pragma omp for schedule(dynamic, 16)
    for (std::size_t wi = 0; wi < windows.size(); ++wi) {
      const Window& w = windows[wi];
      const Clip& clip = data.clips[w.clip];
      const Track& tr = clip.pedestrians[w.track];
      const auto& s = samples[w.clip][w.track];
      const std::size_t H = static_cast<std::size_t>(clip.future);
      const Vec2 p0 = tr.position[s[w.k].row];
      const Vec2 last = p0 - tr.position[s[w.k - 1].row];
      std::vector<Vec2> truth(H);
      for (std::size_t j = 0; j < H; ++j) truth[j] = tr.position[s[w.k + 1 + j].row];
      for (std::size_t m = 0; m < nm; ++m) {
        const std::string& name = params.models[m];
        const std::vector<Vec2> pred = name == "const-vel"  ? extrapolate_const_vel(p0, last, H)
                                       : name == "pref-vel" ? extrapolate_pref_vel(p0, last, tr.position.back(), H)
                                                            : simulate(*sims[m], clip, w, s, params, scratch);
        double sum = 0.0;
        for (std::size_t j = 0; j < H; ++j) sum += (pred[j] - truth[j]).norm();
        outcome[m][wi] = {sum / static_cast<double>(H), (pred[H - 1] - truth[H - 1]).norm()};
      }
    }
  }

  const auto block = [&](auto&& keep) { return summarize_windows(outcome, windows, params, keep); };
  nlohmann::json result;
  result["name"] = data.name;
  result["path"] = data.path;
  result["windows"] = windows.size();
  result["clips"] = data.clips.size();
  result["models"] = block([](const Window&) { return true; });
  result["splits"]["first_window"] = block([](const Window& w) { return w.first; });
  result["splits"]["moving"] = block([](const Window& w) { return w.moving; });
  result["splits"]["near_vehicle"] =
      has_vehicles ? block([](const Window& w) { return w.near_vehicle; }) : nlohmann::json(nullptr);
  return result;
}

std::string predict_csv(const nlohmann::json& result) {
  std::string out = "dataset,split,model,windows,success_rate,success_lo,success_hi,ade,fde\n";
  const auto num = [](const nlohmann::json& v) { return v.is_null() ? std::string() : format_double(v.get<double>()); };
  for (const auto& d : result["datasets"]) {
    std::vector<std::pair<std::string, const nlohmann::json*>> splits = {{"all", &d["models"]}};
    for (const char* s : {"first_window", "moving", "near_vehicle"}) {
      if (!d["splits"][s].is_null()) splits.emplace_back(s, &d["splits"][s]);
    }
    for (const auto& [split, block] : splits) {
      for (const auto& [model, m] : block->items()) {
        out += d["name"].get<std::string>() + "," + split + "," + model + "," +
               std::to_string(m["windows"].get<long long>()) + "," + num(m["success_rate"]) + "," +
               num(m["success_ci95"][0]) + "," + num(m["success_ci95"][1]) + "," + num(m["ade"]) + "," +
               num(m["fde"]) + "\n";
      }
    }
  }
  return out;
}

}  // namespace porca::data
