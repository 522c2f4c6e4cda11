#include "tools/analysis/calibration/calibration_routine.hpp"

#include <random>

#include "planner/portable_random.hpp"

namespace mmc::calibration {

std::vector<Motion> calibration_routine(std::uint64_t seed, int rounds) {
  std::mt19937_64 rng(seed);
  constexpr double kDeg = radians(1.0);
  std::vector<Motion> motions = {Wait{kPullWait}};
  for (int round = 0; round < rounds; ++round) {
    for (const double direction : {1.0, -1.0}) {
      const double turn = planner::uniform_real(rng, 30.0, 120.0) * kDeg * (planner::uniform_unit(rng) < 0.5 ? -1.0 : 1.0);
      motions.push_back(Rotate{turn});
      motions.push_back(Wait{0.5});
      motions.push_back(PivotWalk{direction * 40.0 * kDeg, 4});
      motions.push_back(Wait{1.0});
    }
  }
  return motions;
}

}  // namespace mmc::calibration
