#pragma once
// Choosing the rotation that lines two structures up for a join (docs/architecture.md, "Local planner").
//
// A rotation by β turns every structure about its own centre of mass, so it moves the two
// connection cubes relative to each other. The best β points the vector from cube A to an aim
// point (cube B, or a point beside it) along a wanted direction of the cubes' frame. Not every
// direction is reachable; the angular error left over is minimised over β ∈ (−π, π].

#include "core/geometry.hpp"

namespace mmc::planner {

struct AlignmentGoal {
  Vec2 center_a;  // world centre of mass of A's structure
  Vec2 center_b;  // ... of B's structure
  Vec2 cube_a;    // world centre of A's connection cube
  Vec2 cube_b;    // ... of B's
  double azimuth = 0.0;       // current field azimuth (the cubes' frame)
  Vec2 aim_offset = Vec2::Zero();  // aim point relative to cube B, in the cubes' frame
  Vec2 direction{1.0, 0.0};       // wanted direction from cube A to the aim, cubes' frame
};

struct Alignment {
  double beta = 0.0;    // rotation to make, rad, in (−π, π]
  double error = 0.0;   // angle left between the wanted and the achieved direction, rad
  Vec2 to_aim = Vec2::Zero();  // world vector from cube A to the aim point after the rotation
};

/// The vector from cube A to the aim point after a rotation by `beta`.
Vec2 aim_vector_after(const AlignmentGoal& goal, double beta);

/// The rotation with the smallest angular error; among equal errors, the smallest |β|.
Alignment best_alignment(const AlignmentGoal& goal);

}  // namespace mmc::planner
