#pragma once
// Small random displacements of a start configuration, for the reliability suite: does a
// planner that solves an instance still solve it when every structure sits a little elsewhere,
// as it would after a camera error of that size or a slightly different placement by hand?

#include <cstdint>

#include "core/configuration.hpp"
#include "core/structures.hpp"

namespace mmc::planner {

/// `start` with every structure (every cube, for a start of single cubes) moved rigidly by a
/// displacement drawn uniformly from the disc of radius `max_displacement` (metres); headings
/// and the field are kept, since the field aligns every cube anyway.
///
/// A displacement is only taken if the moved structure stays `wall_clearance` (metres) clear of
/// the walls, overlaps no other cube and comes no nearer than half a cube radius to a face of
/// another structure (so no new connection can be detected, and the start keeps its structures:
/// the perturbed instance is the same problem). Otherwise it is drawn again, up to 100 times;
/// a structure with no admissible draw stays where it is. Structures are moved in order, each
/// checked against the others' current places. Deterministic in `seed`; a zero
/// `max_displacement` returns `start` unchanged.
Configuration perturb_start(const Configuration& start, double max_displacement, double wall_clearance,
                            std::uint64_t seed, const ConnectionTolerance& tolerance = {});

/// A state in the middle of a plan as a real table might hold it instead: every structure moved
/// rigidly by a displacement drawn as above, wherever it is — also up against another structure
/// (no overlap), and along a wall it rests on: the part of a move that would go into a wall is
/// dropped. Structures about to join and structures resting on walls are the ones whose errors
/// matter most, so none is held still (the planner's robustness check).
Configuration perturb_state(const Configuration& state, double max_displacement, std::uint64_t seed,
                            const ConnectionTolerance& tolerance = {});

}  // namespace mmc::planner
