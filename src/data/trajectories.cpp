#include "data/trajectories.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/input_error.h"
#include "core/input_file.h"
#include "core/text_format.h"

namespace porca::data {

namespace fs = std::filesystem;

namespace {

std::vector<std::string_view> split_ws(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t j = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > j) out.push_back(line.substr(j, i - j));
  }
  return out;
}

[[noreturn]] void bad(const std::string& file, std::size_t line, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ": " + what);
}

double number(const std::string& file, std::size_t line, std::string_view field, const char* name) {
  const auto x = parse_double(field);
  if (!x) bad(file, line, std::string("field ") + name + " '" + std::string(field) + "' is not a number");
  return *x;
}

long long whole(const std::string& file, std::size_t line, double x, const char* name) {
  if (x != std::floor(x) || std::fabs(x) > 1e15) bad(file, line, std::string(name) + " is not a whole number");
  return static_cast<long long>(x);
}

/// Appends a row to its track, checking that frames increase within the track.
template <class T>
T& track_for(std::map<long long, T>& tracks, long long id) {
  auto it = tracks.find(id);
  if (it == tracks.end()) {
    it = tracks.emplace(id, T{}).first;
    it->second.id = id;
  }
  return it->second;
}

void check_frame(const std::string& file, std::size_t line, const std::vector<long long>& frames, long long f) {
  if (!frames.empty() && f <= frames.back()) {
    bad(file, line, "frame " + std::to_string(f) + " does not come after frame " +
                        std::to_string(frames.back()) + " of the same track (frames must increase)");
  }
}

/// The most common positive frame difference within tracks: the sampling step.
long long sample_step(const std::vector<Track>& tracks) {
  std::map<long long, long long> count;
  for (const auto& t : tracks) {
    for (std::size_t i = 1; i < t.frames.size(); ++i) ++count[t.frames[i] - t.frames[i - 1]];
  }
  long long best = 1, n = 0;
  for (const auto& [d, c] : count) {
    if (c > n) {
      n = c;
      best = d;
    }
  }
  return best;
}

std::vector<Track> sorted_tracks(std::map<long long, Track>& m) {
  std::vector<Track> v;
  for (auto& [id, t] : m) v.push_back(std::move(t));
  return v;
}

}  // namespace

Clip read_ethucy(const std::string& file) {
  std::istringstream in(without_bom(read_input_file(file, kMaxCsvFileBytes, "a trajectory file")));
  Clip clip;
  clip.file = file;
  clip.format = "ethucy";
  std::map<long long, Track> tracks;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto f = split_ws(line);
    if (f.empty()) continue;
    if (f.size() != 4) bad(file, n, "expected 4 fields (frame ped_id x y), found " + std::to_string(f.size()));
    const long long frame = whole(file, n, number(file, n, f[0], "frame"), "frame");
    const long long id = whole(file, n, number(file, n, f[1], "ped_id"), "ped_id");
    Track& t = track_for(tracks, id);
    check_frame(file, n, t.frames, frame);
    t.frames.push_back(frame);
    t.position.emplace_back(number(file, n, f[2], "x"), number(file, n, f[3], "y"));
  }
  clip.pedestrians = sorted_tracks(tracks);
  clip.sample_step = sample_step(clip.pedestrians);
  clip.sample_dt = 0.4;
  clip.past = 7;
  clip.future = 8;
  return clip;
}

Clip read_obsmat(const std::string& file) {
  std::istringstream in(without_bom(read_input_file(file, kMaxCsvFileBytes, "a trajectory file")));
  Clip clip;
  clip.file = file;
  clip.format = "obsmat";
  std::map<long long, Track> tracks;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto f = split_ws(line);
    if (f.empty()) continue;
    if (f.size() != 8) bad(file, n, "expected 8 fields (frame ped_id x z y vx vz vy), found " + std::to_string(f.size()));
    const long long frame = whole(file, n, number(file, n, f[0], "frame"), "frame");
    const long long id = whole(file, n, number(file, n, f[1], "ped_id"), "ped_id");
    Track& t = track_for(tracks, id);
    check_frame(file, n, t.frames, frame);
    t.frames.push_back(frame);
    t.position.emplace_back(number(file, n, f[2], "pos_x"), number(file, n, f[4], "pos_y"));
    t.velocity.emplace_back(number(file, n, f[5], "v_x"), number(file, n, f[7], "v_y"));
    t.has_velocity = true;
  }
  clip.pedestrians = sorted_tracks(tracks);
  clip.sample_step = sample_step(clip.pedestrians);  // 6 in seq_eth, 10 in seq_hotel
  clip.sample_dt = 0.4;
  clip.past = 7;
  clip.future = 8;
  return clip;
}

namespace {
/// The rows of a CSV file with a header, each row's fields in the order of `header` (found by name
/// in the file's header: any order, other columns ignored).
std::vector<std::vector<std::string_view>> read_csv(const std::string& file, const std::vector<std::string>& header,
                                                    std::vector<std::size_t>& lines, std::string& storage) {
  storage = without_bom(read_input_file(file, kMaxCsvFileBytes, "a trajectory CSV file"));
  std::vector<std::vector<std::string_view>> rows;
  std::string_view text(storage);
  std::size_t n = 0, pos = 0, columns = 0;
  std::vector<std::size_t> column;  // column[i]: where header[i] is in the file
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++n;
    if (trim(line).empty()) continue;
    auto f = split_csv_line(line);
    if (column.empty()) {
      columns = f.size();
      for (const auto& name : header) {
        std::size_t found = f.size();
        for (std::size_t i = 0; i < f.size(); ++i) {
          if (trim(f[i]) != name) continue;
          if (found != f.size()) bad(file, n, "column '" + name + "' appears twice in the header");
          found = i;
        }
        if (found == f.size()) {
          std::string all;
          for (const auto& h : header) all += (all.empty() ? "" : ", ") + h;
          bad(file, n, "the header has no column '" + name + "' (needed: " + all + ", in any order)");
        }
        column.push_back(found);
      }
      continue;
    }
    if (f.size() != columns) bad(file, n, "expected " + std::to_string(columns) + " fields, found " + std::to_string(f.size()));
    std::vector<std::string_view> row;
    row.reserve(header.size());
    for (const std::size_t c : column) row.push_back(f[c]);
    rows.push_back(std::move(row));
    lines.push_back(n);
  }
  if (column.empty()) throw InputError(file + ": empty file");
  return rows;
}
}  // namespace

std::string vci_dataset(const std::string& path, const VciSource& source) {
  if (source.fps && !(*source.fps > 0.0 && *source.fps <= 1000.0)) {
    throw InputError("--fps " + format_double(*source.fps) + ": expected frames per second in (0, 1000]");
  }
  if (source.dataset == "dut" || source.dataset == "citr") return source.dataset;
  if (source.dataset != "auto") throw InputError("--dataset " + source.dataset + ": expected auto | dut | citr");
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.find("dut") != std::string::npos ? "dut" : "citr";
}

Clip read_vci(const std::string& ped_file, bool dut) {
  return read_vci(ped_file, VciSource{dut ? "dut" : "citr", std::nullopt});
}

Clip read_vci(const std::string& ped_file, const VciSource& source) {
  const bool dut = vci_dataset(ped_file, source) == "dut";
  Clip clip;
  clip.file = ped_file;
  clip.format = "vci";
  clip.dataset = dut ? "dut" : "citr";
  clip.sample_step = dut ? 8 : 10;
  clip.fps = source.fps.value_or(dut ? 23.976 : 29.97);
  clip.sample_dt = clip.sample_step / clip.fps;
  clip.past = 3;
  clip.future = 9;
  clip.vehicle_length = dut ? 4.5 : 2.2;
  clip.vehicle_width = dut ? 1.8 : 1.2;
  clip.vehicle_rear_offset = dut ? 0.0 : 0.1;  // CITR: bumpers 1.0 m ahead, 1.2 m behind P_c
  std::string storage;
  std::vector<std::size_t> lines;
  const auto rows = read_csv(ped_file, {"id", "frame", "label", "x_est", "y_est", "vx_est", "vy_est"}, lines, storage);
  std::map<long long, Track> tracks;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& f = rows[r];
    const std::size_t n = lines[r];
    const long long id = whole(ped_file, n, number(ped_file, n, f[0], "id"), "id");
    const long long frame = whole(ped_file, n, number(ped_file, n, f[1], "frame"), "frame");
    Track& t = track_for(tracks, id);
    check_frame(ped_file, n, t.frames, frame);
    t.frames.push_back(frame);
    t.position.emplace_back(number(ped_file, n, f[3], "x_est"), number(ped_file, n, f[4], "y_est"));
    t.velocity.emplace_back(number(ped_file, n, f[5], "vx_est"), number(ped_file, n, f[6], "vy_est"));
    t.has_velocity = true;
  }
  clip.pedestrians = sorted_tracks(tracks);
  const std::string suffix = "_traj_ped_filtered.csv";
  std::string veh_file = ped_file;
  if (veh_file.size() > suffix.size() && veh_file.compare(veh_file.size() - suffix.size(), suffix.size(), suffix) == 0) {
    veh_file = veh_file.substr(0, veh_file.size() - suffix.size()) + "_traj_veh_filtered.csv";
  }
  std::error_code ec;
  if (veh_file != ped_file && fs::is_regular_file(veh_file, ec)) {
    std::string vstorage;
    std::vector<std::size_t> vlines;
    const auto vrows = read_csv(veh_file, {"id", "frame", "label", "x_est", "y_est", "psi_est", "vel_est"}, vlines, vstorage);
    std::map<long long, VehicleTrack> vt;
    for (std::size_t r = 0; r < vrows.size(); ++r) {
      const auto& f = vrows[r];
      const std::size_t n = vlines[r];
      const long long id = whole(veh_file, n, number(veh_file, n, f[0], "id"), "id");
      const long long frame = whole(veh_file, n, number(veh_file, n, f[1], "frame"), "frame");
      VehicleTrack& t = track_for(vt, id);
      check_frame(veh_file, n, t.frames, frame);
      t.frames.push_back(frame);
      t.position.emplace_back(number(veh_file, n, f[3], "x_est"), number(veh_file, n, f[4], "y_est"));
      t.heading.push_back(number(veh_file, n, f[5], "psi_est"));
      t.speed.push_back(number(veh_file, n, f[6], "vel_est"));
    }
    for (auto& [id, t] : vt) {
      double vmax = 0.0;
      for (const double s : t.speed) vmax = std::max(vmax, std::fabs(s));
      t.parked = vmax < 0.2;
      clip.vehicles.push_back(std::move(t));
    }
  }
  return clip;
}

Dataset load_dataset(const std::string& path, const std::string& format, const VciSource& vci) {
  if (format != "auto" && format != "ethucy" && format != "obsmat" && format != "vci") {
    throw InputError("--format " + format + ": unknown format (auto | ethucy | obsmat | vci)");
  }
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": no such file or directory");
  Dataset d;
  d.path = path;
  d.name = fs::path(path).filename().string();
  if (d.name.empty()) d.name = fs::path(path).parent_path().filename().string();
  std::vector<fs::path> files;
  if (fs::is_directory(path, ec)) {
    for (const auto& e : fs::recursive_directory_iterator(path, ec)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
  } else {
    files.push_back(path);
  }
  std::sort(files.begin(), files.end());
  const bool has_obsmat = std::any_of(files.begin(), files.end(), [](const fs::path& p) { return p.filename() == "obsmat.txt"; });
  for (const auto& f : files) {
    const std::string name = f.filename().string();
    const bool is_vci = name.size() > 22 && name.ends_with("_traj_ped_filtered.csv");
    const bool is_obsmat = name == "obsmat.txt";
    bool is_ethucy = false;
    if (!is_obsmat && f.extension() == ".txt") {
      // Benchmark files hold four numbers per line; H.txt, info.txt and the like do not.
      std::istringstream in(read_input_file(f.string(), kMaxCsvFileBytes, "a trajectory file"));
      std::string line;
      while (std::getline(in, line) && trim(line).empty()) {
      }
      const auto fields = split_ws(line);
      is_ethucy = fields.size() == 4 && std::all_of(fields.begin(), fields.end(), [](std::string_view s) {
                    return parse_double(s).has_value();
                  });
      if (is_ethucy && has_obsmat && name.rfind("biwi_", 0) == 0) is_ethucy = false;  // duplicate of obsmat
    }
    if ((format == "auto" || format == "vci") && is_vci) d.clips.push_back(read_vci(f.string(), VciSource{vci.dataset == "auto" ? vci_dataset(path, vci) : vci.dataset, vci.fps}));
    if ((format == "auto" || format == "obsmat") && is_obsmat) d.clips.push_back(read_obsmat(f.string()));
    if ((format == "auto" || format == "ethucy") && is_ethucy) d.clips.push_back(read_ethucy(f.string()));
    if (format == "ethucy" && !fs::is_directory(path, ec) && !is_ethucy) d.clips.push_back(read_ethucy(f.string()));
  }
  if (d.clips.empty()) {
    throw InputError(path + ": no track files of format " + format +
                     " (expected ETH/UCY .txt, obsmat.txt or *_traj_ped_filtered.csv)");
  }
  return d;
}

}  // namespace porca::data
