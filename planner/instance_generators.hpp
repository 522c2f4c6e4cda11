#pragma once
// Random planning instances (docs/architecture.md, "Experiments"): target polyominoes grown from a seed, and initial
// workspace configurations holding a target's cubes.
//
// Both are seeded and bit-deterministic: the same arguments and seed give the same result on
// every standard library (draws go through planner/portable_random.hpp, never through
// std::uniform_*_distribution).

#include <cstdint>
#include <optional>

#include "core/configuration.hpp"
#include "core/polyomino.hpp"

namespace mmc::planner {

/// Cube radius r_C used when none is given: 0.5 mm, a cube of 1 mm edge (the millimetre-scale
/// cubes of docs/architecture.md). Workspace sizes given in r_C (`--workspace 50x50`) scale with it.
inline constexpr double kDefaultCubeRadius = 0.5e-3;

/// A random valid, connected target of `cubes` cubes of which `red` are red, grown cell by cell
/// from one cube: each step draws the colour of the next cube from the cubes still to place
/// (red with probability red_left / cubes_left), then one of the empty cells next to the shape
/// where that colour keeps the shape valid (no same-colour east–west neighbours), uniformly.
///
/// Every request with cubes ≥ 1 and 0 ≤ red ≤ cubes can be met — north–south neighbours always
/// attract, so even an all-red target exists (a column) — and the growth never gets stuck: the
/// cells just north of the top row (or south of the bottom row) have no east–west neighbours
/// and take either colour. Targets with few cubes of one colour therefore come out column-like.
/// Other requests throw UserError.
Polyomino random_target(int cubes, int red, std::uint64_t seed);

struct RandomConfigurationOptions {
  Workspace workspace;                     // metres
  double cube_radius = kDefaultCubeRadius;  // metres
  /// Free space between the walls and every point of every cube, metres; one cube radius when
  /// not given.
  std::optional<double> wall_clearance;
  /// Whether cubes may be placed touching each other, forming sub-assemblies at once as on the
  /// real table. When false every cube starts alone.
  bool allow_contacts = true;
};

/// A random configuration of the target's cubes, in the order of the target's cells (so the
/// i-th cube has the type of target.cells()[i]), at rest, with neutral elevation and a random
/// field azimuth φ in [−π, π) to which every cube is aligned.
///
/// Cubes sit on a square lattice of pitch 2·r_C turned by φ (with a random offset), one per
/// site, each at a site drawn uniformly from the free sites whose cube lies inside the walls
/// less the clearance (a cube turned by φ reaches r_C·(|cos φ| + |sin φ|) from its centre along
/// x and along y). Cubes on neighbouring sites touch
/// exactly, and connect when their magnets attract, as cubes that landed next to each other
/// would; a site that would put two cubes of one colour side by side east–west (they repel) is
/// never used, so every initial structure is a valid polyomino. Cubes on other sites are at
/// least 2·√2·r_C apart, centre to centre. Throws UserError when the options are not positive
/// sizes or the cubes do not fit (no usable site is left for a cube).
Configuration random_configuration(const Polyomino& target, const RandomConfigurationOptions& options,
                                   std::uint64_t seed);

}  // namespace mmc::planner
