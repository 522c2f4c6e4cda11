#pragma once
// Motions of the global field and their cost (docs/architecture.md, "Frames and conventions"; docs/formats.md, "Motions").
//
// A plan is a list of motions. Each motion acts on every structure at once: a rotation turns
// the in-plane field (and with it every structure about its centre of mass), a pivot walk
// tilts and turns the field so that every structure walks, a wait holds the field, and an
// elevation change lifts one pole.

#include <string>
#include <variant>
#include <vector>

#include "core/configuration.hpp"

namespace mmc {

/// Turn the field azimuth by `angle` rad (counter-clockwise positive).
struct Rotate {
  double angle = 0.0;
  bool operator==(const Rotate&) const = default;
};

/// `cycles` pivot-walking cycles with angle `alpha` rad. Positive α walks every structure to
/// the left of its pivot axis (core/polyomino.hpp).
struct PivotWalk {
  double alpha = 0.0;
  int cycles = 1;
  bool operator==(const PivotWalk&) const = default;
};

/// Hold the field for `seconds`.
struct Wait {
  double seconds = 0.0;
  bool operator==(const Wait&) const = default;
};

struct SetElevation {
  Elevation elevation = Elevation::kNeutral;
  bool operator==(const SetElevation&) const = default;
};

using Motion = std::variant<Rotate, PivotWalk, Wait, SetElevation>;

/// The literature's cost metric: |β| for a rotation, |2α| per pivot-walking cycle, 0 otherwise.
double cost(const Motion& motion);
double total_cost(const std::vector<Motion>& motions);

/// Steps of a plan, the other measure of its length: each rotation is one step, each
/// pivot-walking cycle one (waits and elevation changes take none).
struct StepCount {
  int rotations = 0;
  int cycles = 0;
  int total() const { return rotations + cycles; }
  bool operator==(const StepCount&) const = default;
};
StepCount count_steps(const std::vector<Motion>& motions);

/// A short human-readable form: "rotate 45.0°", "walk 3×20.0°", "wait 0.50 s", "south-up".
std::string describe(const Motion& motion);

}  // namespace mmc
