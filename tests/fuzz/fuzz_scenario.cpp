// The scenario reader, and then what `porca run` does with what it accepts: the crowd drawn and
// a few world steps (Box2D asserts on what validation lets through were a crash family).
#include "fuzz_util.h"
#include "core/input_error.h"
#include "core/json_reader.h"
#include "sim/path.h"
#include "core/rng.h"
#include "sim/scenario.h"
#include "sim/world.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace porca;
  try {
    const auto json = parse_json_text(fuzz::text(data, size), "fuzz.json");
    const sim::Scenario s = sim::parse_scenario(json, "fuzz.json", "fuzz");
    long long count = static_cast<long long>(s.crowd.pedestrians.size());
    for (const auto& g : s.crowd.generators) count += g.count;
    if (count > 200) return 0;  // the draw is bounded, only slow
    Rng rng(1);
    auto crowd = sim::generate_crowd(s, rng);
    sim::VehicleState v;
    v.pose = s.vehicle.start;
    v.speed = s.vehicle.start_speed;
    const sim::Path path(s.path.plan ? std::vector<sim::Vec2>{s.vehicle.start.position, s.vehicle.goal}
                                     : s.path.waypoints);
    sim::World world(sim::compile(s), std::move(crowd), v);
    Rng world_rng(2);
    for (int k = 0; k < 3; ++k) world.step(0.5 * s.vehicle.max_speed, 0.1, path, world_rng);
  } catch (const InputError&) {
  }
  return 0;
}
