#pragma once
// A recorded run of a table whose physics is known: the calibration routine played on a
// simulated table with `truth` parameters, written as the lab would record it — every field
// command on MMC_FIELD_CMD, and the tracked poses on MMC_STATE at the camera's rate with the
// camera's noise. What the fitter is tested and measured against: the answer is known.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/configuration.hpp"
#include "core/motion.hpp"
#include "sim/sim_params.hpp"

namespace mmc::calibration {

struct SyntheticCamera {
  double rate = 10.0;        // tracked states per lab second
  double pose_noise = 0.0;   // m, per axis
  std::uint64_t seed = 1;
};

/// Writes the log of `motions` played from `start` (held still for a second first) on a table
/// with `truth`, seen by `camera`.
void write_synthetic_log(const std::filesystem::path& log, const Configuration& start, const std::vector<Motion>& motions,
                         const sim::SimParams& truth, const SyntheticCamera& camera);

}  // namespace mmc::calibration
