#pragma once
// The cube simulator: a Box2D world of magnetic cubes on a walled table (docs/architecture.md, "Physics model").
//
// A Simulator is loaded from a configuration (a snapshot) and stepped at a fixed time step
// under the field the caller sets. Each step applies the magnet forces between nearby cubes,
// the field-alignment torque and the elevation-dependent table friction, advances Box2D, and
// then finds the connections of the new state.
//
// The state is exactly what a snapshot holds (poses and velocities as Box2D's floats, the field,
// the bonds' cooldowns): every step is a function of that state alone, so a world that has been
// running and a fresh world loaded from its snapshot go on bit for bit alike, and planning
// from snapshots is planning in one continuing world. The same snapshot, parameters and field
// sequence give the same states bit for bit; simulators share no state, so many may run on
// different threads.

#include <cstdint>
#include <memory>
#include <vector>

#include "core/configuration.hpp"
#include "core/polyomino_multiset.hpp"
#include "core/structures.hpp"
#include "sim/sim_params.hpp"

namespace mmc::sim {

struct ConnectionEvent {
  double time = 0.0;  // simulated seconds
  Connection connection;
  bool made = true;  // false: broken
};

class Simulator {
 public:
  /// Loads `snapshot` (SI units, as read from a configuration file) into a fresh world.
  explicit Simulator(const Configuration& snapshot, const SimParams& params = {});
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  const SimParams& params() const;
  double cube_radius() const;  // m
  const Workspace& workspace() const;

  const FieldState& field() const;
  void set_field(const FieldState& field);

  /// One fixed time step at the current field.
  void step();
  /// Steps at the current field until at least `seconds` have passed.
  void advance(double seconds);
  double time() const;  // simulated seconds since load
  std::int64_t step_count() const;

  std::size_t cube_count() const;
  /// Cube i in SI units, with its velocity.
  CubeState cube(std::size_t i) const;
  /// The whole state as a configuration (SI, velocities included): a snapshot.
  Configuration snapshot() const;

  /// Connections of the current state, sorted by cube pair.
  const std::vector<Connection>& connections() const;
  /// Structures of the current state with grid coordinates.
  std::vector<Structure> structures() const;
  PolyominoMultiset shapes() const;
  /// Connections made and broken since the last call, in time order.
  std::vector<ConnectionEvent> take_connection_events();
  /// Bonds broken by overload since load (the faces may still touch, held by magnets alone).
  std::int64_t bonds_broken() const;

  /// Every cube is within the settle tolerances of the field (angle and angular speed).
  bool is_aligned() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mmc::sim
