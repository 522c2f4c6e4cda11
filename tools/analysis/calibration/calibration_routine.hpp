#pragma once
// The calibration routine: a short, seeded list of motions that a lab runs on its cubes and
// records (`mmcd --run-motions`), so that `mmc calibrate-sim` can fit the simulator to it.
//
// A wait lets cubes placed a little apart pull together (the magnets against the friction): pairs
// placed 3 to 3.4 r_C apart on the field's axis join within it at the default physics and down to
// about 60 % of its strength over friction rate, so a join does not fall into a walk (where a
// join a step earlier moves the domino's whole path, a cliff in the fit). Then rounds of a
// rotation to a seeded heading and a few pivot-walking cycles in each direction (the pivot step,
// which the nominal friction fraction sets), with waits between them.

#include <cstdint>
#include <vector>

#include "core/motion.hpp"

namespace mmc::calibration {

/// Lab seconds of the first wait, for the pulls.
inline constexpr double kPullWait = 14.0;

/// `rounds` rounds of the routine (each ~35 s of lab time at the literature's speed limit).
std::vector<Motion> calibration_routine(std::uint64_t seed, int rounds = 3);

}  // namespace mmc::calibration
