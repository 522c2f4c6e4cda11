#pragma once
// The point-dipole magnets of the cubes and the forces between them (docs/architecture.md, "Physics model").
//
// Internal units (sim/sim_params.hpp): lengths in r_C. Moments are unit vectors; the strength
// μ of MagnetParams carries the magnitude.

#include <array>

#include "core/cube.hpp"
#include "core/geometry.hpp"
#include "sim/sim_params.hpp"

namespace mmc::sim {

struct Magnet {
  Vec2 position;  // world
  Vec2 moment;    // unit, pointing from the magnet's south to its north pole
};

/// A cube's four magnets in face order N, E, S, W: each sits `offset` from the centre on its
/// face normal, its moment pointing out of the face when it shows a north pole, in otherwise.
std::array<Magnet, 4> cube_magnets(CubeType type, const Pose2& pose, double offset);
/// The same from the cube's centre and the unit direction of its north face (saves the
/// trigonometry when the caller has it).
std::array<Magnet, 4> cube_magnets(CubeType type, const Vec2& center, const Vec2& north, double offset);

/// Force on magnet `b` from magnet `a`:
///   F = μ/r⁴ · ( m_b (m_a·r̂) + m_a (m_b·r̂) + r̂ (m_a·m_b) − 5 r̂ (m_a·r̂)(m_b·r̂) ),
/// r̂ the unit vector from a to b, r clamped from below to `min_separation`. The force on `a`
/// is −F.
Vec2 dipole_force(const Magnet& a, const Magnet& b, double strength, double min_separation);

/// Force and torque on one body, about its centre.
struct Wrench {
  Vec2 force = Vec2::Zero();
  double torque = 0.0;
};

/// Adds the forces between two cubes' magnets to their wrenches: only the
/// `params.nearest_pairs` closest of the 16 magnet pairs act, each force applied at its magnet.
void add_magnet_forces(const std::array<Magnet, 4>& a, const Vec2& center_a,
                       const std::array<Magnet, 4>& b, const Vec2& center_b,
                       const MagnetParams& params, Wrench& wrench_a, Wrench& wrench_b);

}  // namespace mmc::sim
