#pragma once
// Uniform draws over std::mt19937_64 that give the same numbers with every standard library.
//
// std::mt19937_64 itself is fully specified by the C++ standard, but std::uniform_int_distribution
// and std::uniform_real_distribution are not: libstdc++ and libc++ turn the same engine output
// into different numbers. Seeded instances (targets, configurations, experiments) must be the
// same everywhere, so every draw goes through these few functions instead.

#include <cstdint>
#include <random>

namespace mmc::planner {

/// A uniform integer in [0, n); n must be positive. Rejection sampling, so no value is favoured.
std::uint64_t uniform_index(std::mt19937_64& rng, std::uint64_t n);

/// A uniform double in [0, 1) with 53 random bits.
double uniform_unit(std::mt19937_64& rng);

/// A uniform double between lo and hi: lo + (hi − lo)·uniform_unit (so hi only by rounding).
double uniform_real(std::mt19937_64& rng, double lo, double hi);

/// A standard normal draw (Box–Muller on two uniform draws; the second value is dropped).
double standard_normal(std::mt19937_64& rng);

}  // namespace mmc::planner
