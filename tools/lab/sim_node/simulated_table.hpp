#pragma once
// The simulated table of a sim lab: a Simulator stepped at its fixed time step up to the lab
// time the caller asks for, under the field the lab last sent, with an optional disturbance
// that makes the world depart from any plan (a test hook).
//
// Stepping is deterministic — the same start and the same field at the same step give the same
// states — only how far to step is decided by the wall clock (tools/lab/sim_node/sim_node.hpp).

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <vector>

#include "core/configuration.hpp"
#include "core/structures.hpp"
#include "sim/sim_params.hpp"
#include "sim/simulator.hpp"

namespace mmc::sim_node {

struct Disturbance {
  /// When the first connection of the run forms, move its higher-index cube this far (m)
  /// further away from its partner (kept inside the walls), and the bond is gone.
  std::optional<double> separate_first_join;
};

class SimulatedTable {
 public:
  SimulatedTable(const Configuration& start, const sim::SimParams& params, Disturbance disturbance,
                 std::ostream& log);

  /// The field from the next step on.
  void set_field(const FieldState& field);
  /// Steps until the table's time reaches `time` (lab seconds since the start); returns the
  /// number of steps taken. `on_step` (if any) is called after every step.
  std::int64_t advance_to(double time, const std::function<void()>& on_step = {});

  /// Lab seconds simulated since the start (across reloads).
  double time() const { return time_offset_ + sim_.time(); }
  std::int64_t steps() const { return steps_; }
  double time_step() const { return sim_.params().time_step; }
  const FieldState& field() const { return sim_.field(); }
  Configuration snapshot() const { return sim_.snapshot(); }
  std::vector<Structure> structures() const { return sim_.structures(); }
  /// Whether the disturbance has happened.
  bool disturbed() const { return disturbed_; }
  /// An operator's hand puts each of `cubes` (valid indices) down alone — or, when `whole`,
  /// each structure holding one of them, bonds kept — at rest with its heading, at the nearest
  /// place where no other cube is within magnet reach plus a cube radius, clear of the walls;
  /// failing one, where the nearest other cube is farthest. A structure to be moved whole that
  /// is out of everyone's reach already is set down at least two cube widths away, at the free
  /// place nearest the middle of the table (mmcd asks because its planner found no way from
  /// where things are). Bonds between the parted are gone.
  void pull_apart(const std::vector<int>& cubes, bool whole = false);
  /// Times pull_apart was done.
  int hand_separations() const { return hand_separations_; }

 private:
  void step();
  void separate(const Connection& joined, double distance);
  // Continues from `moved` in a fresh world (its velocities zeroed), keeping the table's time.
  void reload(Configuration moved);

  sim::SimParams params_;
  sim::Simulator sim_;
  Disturbance disturbance_;
  std::ostream& log_;
  double time_offset_ = 0.0;  // simulated time of the worlds before the last reload
  std::int64_t steps_ = 0;
  bool disturbed_ = false;
  int hand_separations_ = 0;
};

}  // namespace mmc::sim_node
