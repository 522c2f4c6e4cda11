#pragma once
// A fit problem from a recorded lab run: the field commands that were sent (MMC_FIELD_CMD) and
// the poses the vision node tracked (MMC_STATE) — never the simulator's truth, which a real
// lab does not have.
//
// Times are lab times. A simulated table's log holds its clock (MMC_LAB_CLOCK): a command is
// placed at the lab time it is for, a tracked state at its frame's (the table's camera stamps
// frames in lab time), so that a lab that ran slower than its time scale, or a camera's latency,
// does not shift one against the other. A real table's messages carry wall-clock stamps (capture
// time, send time), scaled by `time_scale` (1 for a real table). The problem starts at the first
// complete tracked state, the cubes taken to be at rest there (as they are when a lab starts a
// run: mmcd waits for them to be still), and holds every later one.

#include <filesystem>

#include "tools/analysis/calibration/sim_fit.hpp"

namespace mmc::calibration {

/// Throws UserError naming the log when it has no commands, no complete tracked state before
/// the motions, or none after them.
FitProblem fit_problem_from_log(const std::filesystem::path& log, double time_scale = 1.0);

}  // namespace mmc::calibration
