#pragma once
// Every constant of the cube simulator, with its unit and default (docs/architecture.md, "Physics model").
//
// Inside the simulator lengths are in cube radii r_C, masses in cube masses and time in
// seconds: Box2D works best with bodies of size ~1, and the model's constants then do not
// depend on the physical cube size; sim/simulator.cpp converts to SI at the boundary. The defaults
// were chosen against the behaviour checks of tests/sim/ (see the notes on each); a lab
// calibrates them against its own cubes with `mmc simulate --params sim.json`.

#include <filesystem>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/field_trajectory.hpp"
#include "core/json_reader.hpp"
#include "core/structures.hpp"

namespace mmc::sim {

struct MagnetParams {
  /// Dipole force coefficient μ (3μ0/4π·|m|², folded into one number) in
  /// m_cube·r_C⁵/s²: two coaxial magnets a distance r apart pull with 2μ/r⁴.
  double strength = 2.0;
  /// Distance of each magnet from the cube centre, r_M/r_C (0.75 in the reference thesis).
  double offset = 0.75;
  /// Cube pairs with centres farther apart than this (r_C, 4 to 50) do not interact. At least
  /// 4, so that every pair of cubes that could touch within a step is among them.
  double critical_distance = 5.0;
  /// Per interacting cube pair, only the this many closest of the 16 magnet pairs act.
  int nearest_pairs = 4;
  /// Magnet separations are clamped from below to this (r_C) against blow-ups.
  double min_separation = 0.3;
};

struct AlignmentParams {
  /// Torque per cube toward the field: stiffness·sin(φ − θ), in m_cube·r_C²/s².
  double stiffness = 3000.0;
};

struct FrictionParams {
  /// Viscous table friction rate γ (1/s): a contact point moving at v feels −γ·m·v.
  double rate = 10.0;
  /// Fraction w of a cube's friction that acts at its centre whatever the elevation (the
  /// "nominal" friction); the rest acts at the pivot edge when the field is tilted. The
  /// reference uses 0.35, which moves the centre of rotation a third of the way to the centre
  /// of mass and shortens every pivot step to 65 % of 2·sin(α/2)·|a|; with implicit friction
  /// the simulator is stable without it, and 0.02 keeps steps within ~5 % of the formula.
  double nominal_fraction = 0.02;
  /// Rotational drag of a cube on the table, as a rate (1/s): torque −rate·I·ω.
  double angular_rate = 10.0;
  /// Coulomb friction coefficients of Box2D contacts.
  double cube_cube = 0.2;
  double cube_wall = 0.1;
};

/// Connected faces are held rigidly (a Box2D weld at the ideal relative pose) until the weld
/// has to carry more than the magnets can: then the bond breaks and magnet forces alone act
/// between the two cubes again.
struct BondParams {
  /// A bond breaks above this force, as a multiple of the pull of two touching face magnets,
  /// 2μ/(2·(1 − r_M/r_C))⁴. Real cubes hold far more than table friction can pull: at 10,
  /// no bond breaks while tetrominoes pivot-walk (at 1 the flip of the pivot edge already tears
  /// a vertical I apart), while two cubes flung apart at 40 r_C/s part.
  double break_force = 10.0;
  /// ...or above this torque, as a multiple of that pull times r_C.
  double break_torque = 10.0;
  /// After breaking, two cubes can bond again only after this time (s).
  double rebond_delay = 0.2;
};

struct SettleParams {
  /// A structure is aligned when every cube is within this of the field azimuth (rad)...
  double angle_tolerance = radians(0.5);
  /// ...and turns slower than this (rad/s).
  double angular_speed_tolerance = 0.02;
  /// Longest wait for alignment after a rotation (s).
  double max_time = 5.0;
};

/// How one cube differs from the nominal one: a real batch scatters in magnet strength (the
/// moment: pull between cubes i and j scales with magnet_i·magnet_j, the alignment torque with
/// magnet_i) and in friction with the table (every table contact of the cube scales with it).
/// Bonds keep the nominal break limits.
struct CubeVariation {
  double magnet = 1.0;
  double friction = 1.0;
  bool operator==(const CubeVariation&) const = default;
};

struct SimParams {
  /// Fixed simulation step (s). Friction and alignment are implicit, so the step is bounded
  /// by accuracy, not stability: halving it changes pivot-walk steps by < 0.2 %.
  double time_step = 1.0 / 60.0;
  int velocity_iterations = 6;
  int position_iterations = 2;
  /// Field rotation speed limit (rad/s); the literature uses π/8.
  double max_angular_speed = kPi / 8.0;
  MagnetParams magnet;
  AlignmentParams alignment;
  FrictionParams friction;
  BondParams bonds;
  SettleParams settle;
  /// When two touching faces count as connected (core/structures.hpp).
  ConnectionTolerance connection;
  /// Per cube, in cube order: empty for nominal cubes, else one entry per cube of the world.
  std::vector<CubeVariation> per_cube;

  /// The trajectory options matching these parameters: speed limit, one sample per step.
  TrajectoryOptions trajectory_options() const { return {max_angular_speed, 1.0 / time_step}; }
};

/// Reads parameters; every key is optional (defaults above), unknown keys are errors.
SimParams sim_params_from_json(const JsonReader& in);
SimParams read_sim_params_file(const std::filesystem::path& path);
nlohmann::json to_json(const SimParams& params);

}  // namespace mmc::sim
