#pragma once
// Friction of the cubes with the table, and the implicit velocity update that applies it.
//
// The table is a 2-D world, so pivoting is made by *where* friction acts (docs/architecture.md, "Physics model"):
// at cube centres when the field is in the plane; at the pivot edge of the northern-most (or
// southern-most) row when a pole is lifted. Friction is viscous, −c·v(p) at each contact
// point p. It is stiff, so it is integrated implicitly together with the linearised alignment
// spring: unconditionally stable at any friction rate and step.

#include <vector>

#include "core/geometry.hpp"
#include "sim/magnets.hpp"

namespace mmc::sim {

/// A point where the table holds a body: offset from the body centre (world orientation) and
/// viscous coefficient c (force per speed).
struct TableContact {
  Vec2 offset = Vec2::Zero();
  double coefficient = 0.0;
};

struct BodyInertia {
  double mass = 1.0;
  double inertia = 1.0;  // about the centre
};

/// Velocity after one step h of
///   M·(u' − u) = h·(applied − D·u' − K·h·u'),
/// where D collects the contacts' friction and the rotational drag `angular_drag` (torque per
/// angular speed), and K the torsional `spring` stiffness (torque per radian, ≥ 0).
Twist2 implicit_velocity_step(const Twist2& velocity, const BodyInertia& body, const Wrench& applied,
                              const std::vector<TableContact>& contacts, double angular_drag,
                              double spring, double h);

}  // namespace mmc::sim
