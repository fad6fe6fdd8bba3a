// Real pedestrian (and vehicle) tracks for the prediction benchmark (the paper's Table I), read
// from three formats (docs/DATA.md says where each data set comes from):
//  - "ethucy": the ETH/UCY benchmark text files, `frame ped_id x y`, one sample per 0.4 s;
//  - "obsmat": the original BIWI annotation, `frame ped_id x z y vx vz vy` (x = column 3,
//    y = column 5), one sample per 0.4 s (6 frames in seq_eth, 10 in seq_hotel);
//  - "vci": the CITR/DUT filtered CSVs, `id,frame,label,x_est,y_est,vx_est,vy_est`, one row per
//    video frame, with a `_traj_veh_filtered.csv` vehicle file beside each pedestrian file.
// Errors (missing file, unknown format, malformed row, frames not increasing within a track)
// are InputError naming the file and line.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "models/geometry.h"

namespace porca::data {

using models::Vec2;

struct Track {
  long long id = 0;
  std::vector<long long> frames;  ///< Strictly increasing.
  std::vector<Vec2> position;     ///< m.
  std::vector<Vec2> velocity;     ///< m/s, from the file when it has them.
  bool has_velocity = false;
};

struct VehicleTrack {
  long long id = 0;
  std::vector<long long> frames;
  std::vector<Vec2> position;
  std::vector<double> heading;  ///< rad.
  std::vector<double> speed;    ///< m/s.
  bool parked = false;          ///< Never faster than 0.2 m/s: a static obstacle.
};

/// One recording: pedestrians (and vehicles) that share a clock and a frame.
struct Clip {
  std::string file;
  std::string format;  ///< ethucy | obsmat | vci
  std::string dataset;  ///< vci: dut | citr (VciSource), as read.
  double fps = 0.0;     ///< vci: frames per second, as read.
  std::vector<Track> pedestrians;
  std::vector<VehicleTrack> vehicles;
  long long sample_step = 1;  ///< Frames per sample.
  double sample_dt = 0.4;     ///< s per sample.
  int past = 7;               ///< h: past samples a window needs.
  int future = 8;             ///< H: samples predicted.
  double vehicle_length = 0.0, vehicle_width = 0.0;  ///< m.
  double vehicle_rear_offset = 0.0;  ///< m: footprint centre behind the tracked point.
};

struct Dataset {
  std::string name;
  std::string path;
  std::vector<Clip> clips;
};

/// The two recordings in the vci format differ in frame rate and vehicle: DUT (every 8th frame of
/// 23.976 fps; cars 4.5 x 1.8 m) and CITR (every 10th of 29.97 fps; the golf cart 2.2 x 1.2 m).
/// Files carry neither, so the set is given (`porca import --dataset`) or, by default, taken
/// from the path: "dut" anywhere in it (any case) means DUT.
struct VciSource {
  std::string dataset = "auto";  ///< auto | dut | citr.
  /// Frames per second of the recording; default the set's (23.976 DUT, 29.97 CITR).
  std::optional<double> fps;
};
/// Every track file under `path` (a file or a directory, searched recursively in name order).
/// `format`: auto | ethucy | obsmat | vci. ETH/UCY text files that duplicate an obsmat.txt of
/// the same data set (biwi_*.txt beside original/obsmat.txt) are skipped: obsmat has the true
/// time base. Throws InputError.
Dataset load_dataset(const std::string& path, const std::string& format = "auto", const VciSource& vci = {});

Clip read_ethucy(const std::string& file);
Clip read_obsmat(const std::string& file);
/// `source.dataset` resolved for `path`: "dut" or "citr". Throws InputError for another value
/// or an fps outside (0, 1000].
std::string vci_dataset(const std::string& path, const VciSource& source);
/// Columns are found by their header names (any order; other columns are ignored).
Clip read_vci(const std::string& ped_file, const VciSource& source = {});
Clip read_vci(const std::string& ped_file, bool dut);

}  // namespace porca::data
