#include "tools/analysis/calibration/synthetic_log.hpp"

#include <cmath>
#include <random>

#include <mmc/field_cmd_t.hpp>
#include <mmc/workspace_state_t.hpp>

#include "core/structures.hpp"
#include "planner/portable_random.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc::calibration {

void write_synthetic_log(const std::filesystem::path& path, const Configuration& start, const std::vector<Motion>& motions,
                         const sim::SimParams& truth, const SyntheticCamera& camera) {
  lcm_log::EventLogWriter log(path);
  sim::Simulator sim(start, truth);
  std::mt19937_64 rng(camera.seed);
  std::int64_t seq = 0;
  double next_frame = 0.0;
  const auto utime = [&] { return std::llround(sim.time() * 1e6); };
  // The field of the step that starts at `time`.
  const auto command = [&](double time) {
    field_cmd_t m{};
    m.utime = std::llround(time * 1e6);
    m.seq = seq++;
    m.azimuth = sim.field().azimuth;
    m.elevation = lcm_bridge::to_lcm(sim.field().elevation);
    m.magnitude = 0.003;
    log.write_message(m.utime, "MMC_FIELD_CMD", m);
  };
  const auto observe = [&] {
    if (sim.time() + 1e-9 < next_frame) return;
    next_frame += 1.0 / camera.rate;
    Configuration seen = sim.snapshot();
    for (CubeState& c : seen.cubes) {
      c.velocity.reset();
      const double dx = planner::standard_normal(rng);
      c.pose.position += camera.pose_noise * Vec2(dx, planner::standard_normal(rng));
    }
    log.write_message(utime(), "MMC_STATE", lcm_bridge::to_lcm(seen, find_structures(seen), {utime(), seq++}));
  };
  // A second at rest under the start's field, then the motions, each step's field commanded.
  for (std::int64_t k = 0; k < std::llround(1.0 / truth.time_step); ++k) {
    observe();
    command(sim.time());
    sim.step();
  }
  sim::replay(sim, motions, [&](const sim::Simulator& s) {
    command(s.time() - truth.time_step);
    observe();
    return true;
  });
}

}  // namespace mmc::calibration
