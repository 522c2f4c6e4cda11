#pragma once
// The calibration routine: a short, seeded list of motions that a lab runs on its cubes and
// records (`mmcd --run-motions`), so that `mmc calibrate-sim` can fit the simulator to it.
//
// A wait lets cubes placed a little apart pull together (the magnets against the friction);
// then rounds of a rotation to a seeded heading and a few pivot-walking cycles in each direction
// (the pivot step, which the nominal friction fraction sets), with waits between them.

#include <cstdint>
#include <vector>

#include "core/motion.hpp"

namespace mmc::calibration {

/// `rounds` rounds of the routine (each ~35 s of lab time at the literature's speed limit).
std::vector<Motion> calibration_routine(std::uint64_t seed, int rounds = 3);

}  // namespace mmc::calibration
