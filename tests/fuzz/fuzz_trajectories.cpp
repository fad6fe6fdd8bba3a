// The three trajectory formats of `porca predict`, and its evaluation of what they accept. The
// first byte picks the format; for vci the rest is the pedestrian file, then after a line
// "#vehicles" the vehicle file beside it.
#include <filesystem>

#include "data/predict.h"
#include "data/trajectories.h"
#include "fuzz_util.h"
#include "core/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace porca;
  if (size < 1) return 0;
  const int format = data[0] % 3;
  const std::string body = fuzz::text(data + 1, size - 1);
  try {
    data::Dataset d;
    if (format == 0) {
      d.clips.push_back(data::read_ethucy(fuzz::scratch_file("ethucy.txt", data + 1, size - 1)));
    } else if (format == 1) {
      d.clips.push_back(data::read_obsmat(fuzz::scratch_file("obsmat.txt", data + 1, size - 1)));
    } else {
      const auto cut = body.find("\n#vehicles\n");
      const std::string ped = body.substr(0, cut);
      const std::string veh = cut == std::string::npos ? std::string() : body.substr(cut + 11);
      const std::string dir = "/tmp/porca-fuzz-" + std::to_string(::getpid()) + "-vci";
      std::filesystem::create_directories(dir);
      const auto write = [&](const std::string& name, const std::string& t) {
        std::ofstream(dir + "/" + name, std::ios::binary | std::ios::trunc) << t;
        return dir + "/" + name;
      };
      write("clip_traj_veh_filtered.csv", veh);
      d.clips.push_back(data::read_vci(write("clip_traj_ped_filtered.csv", ped), size % 2 == 0));
    }
    if (d.clips[0].pedestrians.size() > 60) return 0;
    data::PredictParams p;
    p.threads = 1;
    (void)data::evaluate_dataset(d, p);
  } catch (const InputError&) {
  }
  return 0;
}
