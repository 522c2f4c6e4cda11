#pragma once
// Uniform draws over std::mt19937_64 that give the same numbers with every standard library.
//
// std::mt19937_64 itself is fully specified by the C++ standard, but std::uniform_int_distribution
// and std::uniform_real_distribution are not: libstdc++ and libc++ turn the same engine output
// into different numbers. Seeded instances (targets, configurations, experiments) must be the
// same everywhere, so every draw goes through these few functions instead.

#include <cstdint>
#include <random>
#include <string_view>

namespace mmc::planner {

/// A uniform integer in [0, n); n must be positive. Rejection sampling, so no value is favoured.
std::uint64_t uniform_index(std::mt19937_64& rng, std::uint64_t n);

/// A uniform double in [0, 1) with 53 random bits.
double uniform_unit(std::mt19937_64& rng);

/// A uniform double between lo and hi: lo + (hi − lo)·uniform_unit (so hi only by rounding).
double uniform_real(std::mt19937_64& rng, double lo, double hi);

/// A seed derived from a base seed and a tag (FNV-1a of the tag mixed into the base by
/// SplitMix64's finaliser): seeds follow from names rather than from places in a list, spread
/// over all bits, and stay below 2^53, so every JSON reader (also those that hold numbers as
/// doubles) keeps them exact.
std::uint64_t derive_seed(std::uint64_t base, std::string_view tag);

/// A standard normal draw (Box–Muller on two uniform draws; the second value is dropped).
double standard_normal(std::mt19937_64& rng);

}  // namespace mmc::planner
