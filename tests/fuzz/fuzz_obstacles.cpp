// The obstacles JSON of `porca crowd`, the obstacle partition built from it and queried.
#include "fuzz_util.h"
#include "models/obstacle_set.h"
#include "sim/crowd_file.h"
#include "core/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace porca;
  try {
    const auto polygons = read_obstacles_json(fuzz::scratch_file("obstacles.json", data, size));
    const models::ObstacleSet set(polygons);
    std::vector<std::pair<double, int>> near;
    for (const auto& p : {models::Vec2(0, 0), models::Vec2(1, 2), models::Vec2(-3, 5)}) set.query(p, 25.0, near);
  } catch (const InputError&) {
  }
  return 0;
}
