#pragma once
// The lab configuration: one JSON file that says what the lab is made of, read by `mmcd` and
// by `mmc sim-node` (an example is tools/examples/lab/sim_lab.json). File paths are relative to
// the file's folder; lengths in metres, angles in radians, rates in Hz of wall-clock time.
//
//   {
//     "lcm_url": "udpm://239.255.76.67:7667?ttl=0",   every node of the lab uses it
//     "vision": "vision.json",      the vision node's configuration (vision/vision_config.hpp):
//                                   its tag table is the lab's cubes (row i is cube i), its
//                                   calibration, workspace and cube radius are the lab's
//     "coils": "coils.json",        the coil driver's configuration, with its backend — sim,
//                                   emulator or serial (coil_driver/coil_config.hpp); optional:
//                                   without it no coil driver runs, and a simulated table
//                                   must take MMC_FIELD_CMD directly
//     "auth_key": "lab.key",        the key that authenticates field commands, coil resets and
//                                   goals (docs/security.md), mode 0600; optional: without it
//                                   mmcd makes a key per run, so only it can command the coils
//                                   and goals come only from --goal
//     "time_scale": 8,              lab seconds per wall second (optional, 1): a simulated
//                                   table runs faster than real time; a real one needs 1
//     "table": {"kind": "real"}     the camera of vision.json watches real cubes
//            | {"kind": "sim", ...} the simulator stands in for table, camera and cubes (below)
//     "sim_params": {...} | "sim.json"   the physics model (sim/sim_params.hpp), for the
//                                   simulated table and the planner alike (optional)
//     "planner": {"strategy": "min-dist", "timeout": 60, "jobs": 2, "improve": 0, "local": {...}}
//                                   global planner options; "local" as local_planner_options.hpp
//                                   (all optional)
//     "executor": {...}             how plans are run (ExecutorSettings; all optional)
//     "supervision": {"max_restarts": 2, "stop_timeout": 10}   (optional)
//   }
//
// A simulated table ({"kind": "sim"}):
//   "input": "coil_cmd" | "field_cmd"   what moves the field: the coil set-points on
//                                   MMC_COIL_CMD through the coils' field model, or the field
//                                   commands on MMC_FIELD_CMD (optional, "coil_cmd")
//   "initial": {"configuration": "start.json"}
//            | {"random_seed": 3, "allow_contacts": false}   where the cubes start
//   "truth_rate": 20,               MMC_SIM_TRUTH messages per second (optional, 20)
//   "min_field": 1e-4,              T: a weaker field (coils off) leaves the cubes as they are
//                                   (optional, 1e-4)
//   "camera": {"width": 960, "height": 768, "focal_px": 4800, "height_m": 0.3, "aim": [x, y],
//              "tilt": 0.03, "yaw": 0.02,           the overhead camera (sim/render/camera_model.hpp)
//              "fps": 10, "jpeg_quality": 80,      frames per wall second, JPEG quality
//              "effects": {"blur_sigma_px", "noise_sigma", "illumination_drop",
//                          "illumination_direction", "supersampling"}}   (optional)
//   "hand": {"delay": 10}           an emulated operator: MMC_SEPARATE requests (authenticated)
//                                   are carried out this many lab seconds after they arrive,
//                                   each named cube (or structure, with `whole`) put down
//                                   where no other is within magnet reach (optional: without
//                                   it nobody answers them)
//   "disturbance": {"separate_first_join": 0.008}  a test hook: when the first connection of
//                                   the run forms, its higher-index cube is moved this far
//                                   away from its partner — the world departs from the plan
//
// How the simulated table differs from the planner's model, as a real one does (all optional;
// without them the table is the model):
//   "physics": {...} | "table.json" the table's own simulator parameters (sim/sim_params.hpp),
//                                   instead of the lab's "sim_params" the planner uses
//   "scatter": {"magnet": 0.15, "friction": 0.2, "seed": 1}   every cube's magnet strength and
//                                   table friction drawn uniformly from 1 ± these fractions
//   "field": {"gain": [gx, gy, gz], "cross_coupling": [[3×3]], "offset": [bx, by, bz],
//             "azimuth_offset": rad}   the coils' true field, B = (1 + C)·M·diag(g)·I + b₀ + Δb₀
//                                   against the coil driver's M, b₀ (currents input only), and
//                                   the field turned by azimuth_offset in the plane
//   "camera": {..., "pose_noise": m, "dropped": 0.05, "latency": s, "seed": 1}   the camera
//                                   sees every cube moved by Gaussian noise of this standard
//                                   deviation per axis, misses a cube's tag with this
//                                   probability per frame, and shows the table as it was
//                                   `latency` lab seconds before the frame is sent
//
// Errors name the file and JSON path, or both files when two disagree (a camera size that is
// not the calibration's, a start whose cubes are not the tag table's).

#include <filesystem>
#include <optional>
#include <string>
#include <variant>

#include "coil_driver/coil_config.hpp"
#include "core/configuration.hpp"
#include "planner/connection_options.hpp"
#include "planner/local_planner_options.hpp"
#include "planner/search_effort.hpp"
#include "sim/render/camera_frame.hpp"
#include "sim/render/camera_model.hpp"
#include "sim/sim_params.hpp"
#include "vision/vision_config.hpp"

namespace mmc::lab {

/// What moves the simulated field.
enum class SimInput { kCoilCommands, kFieldCommands };

/// What the simulated camera gets wrong, as a real one does.
struct CameraErrors {
  double pose_noise = 0.0;  // m, standard deviation per axis of every cube's seen position
  double dropped = 0.0;     // probability that a cube's tag is missing from a frame
  double latency = 0.0;     // lab s between the state a frame shows and its sending
  std::uint64_t seed = 0;
};

struct SimCamera {
  sim::OverheadCameraSpec spec;
  double fps = 10.0;  // frames per wall-clock second
  int jpeg_quality = 80;
  sim::ImagingEffects effects;
  CameraErrors errors;
};

/// Per-cube scatter of the simulated cubes: factors drawn uniformly from 1 ± these fractions.
struct CubeScatter {
  double magnet = 0.0;
  double friction = 0.0;
  std::uint64_t seed = 0;
};

/// The coils' true field against the coil driver's model M, b₀:
/// B = (1 + cross_coupling)·M·diag(gain)·I + b₀ + offset, turned by azimuth_offset in the plane.
struct TrueField {
  coil::Vec3 gain = coil::Vec3::Ones();
  coil::Mat3 cross_coupling = coil::Mat3::Zero();
  coil::Vec3 offset = coil::Vec3::Zero();  // T
  double azimuth_offset = 0.0;             // rad
};

/// A random start of the lab's cubes (planner/instance_generators.hpp).
struct RandomStart {
  std::uint64_t seed = 0;
  bool allow_contacts = false;
};
using InitialCubes = std::variant<Configuration, RandomStart>;

struct SimTable {
  SimInput input = SimInput::kCoilCommands;
  InitialCubes initial;
  double truth_rate = 20.0;
  double min_field = 1e-4;
  SimCamera camera;
  std::optional<double> separate_first_join;  // m
  std::optional<double> hand_delay;           // lab s; none: no emulated operator
  std::optional<sim::SimParams> physics;  // the table's own; the lab's sim_params when empty
  CubeScatter scatter;
  TrueField field;
};

struct PlannerSettings {
  planner::Strategy strategy = planner::Strategy::kMinDist;
  double timeout_s = 60.0;  // wall clock, per plan
  int jobs = 2;
  planner::SearchEffort effort;
  planner::LocalPlannerOptions local;
};

struct ExecutorSettings {
  /// Field commands per wall second, while moving and while holding (the coil driver's
  /// watchdog needs them).
  double command_rate = 100.0;
  /// Field magnitude of every command, T.
  double field_magnitude = 0.003;
  /// Fastest field rotation, rad per lab second; the planner's model uses it too.
  double max_angular_speed = kPi / 8.0;
  /// Replans after departures before the goal fails.
  int max_replans = 5;
  /// A state is stable after this many consecutive MMC_STATE messages that track every cube,
  /// show the same structures and move no cube further than `stable_distance` (r_C).
  int stable_states = 3;
  double stable_distance = 0.1;
  /// Longest wait for a stable state, wall seconds.
  double state_timeout = 30.0;
  /// After each walk of a join the two structures may be this far (r_C) from where the model
  /// has them; farther, the join is planned again from the tracked state...
  double drift = 0.25;
  /// ...at most this many times per join before the whole goal is planned again.
  int max_local_replans = 20;
  /// A long walk is checked at least this often (lab s).
  double check_every = 8.0;
  /// When the planner cannot start because structures are in no assembly of the goal, wait
  /// this long (lab s) for a hand to pull apart the cubes asked for on MMC_SEPARATE; 0: the
  /// goal fails at once.
  double separation_wait = 300.0;
};

struct Supervision {
  /// A node that dies is restarted this many times (the simulated table never: its world
  /// would be lost).
  int max_restarts = 2;
  /// How long a stopping node may take before it is killed, wall seconds.
  double stop_timeout = 10.0;
};

struct LabConfig {
  std::filesystem::path file;
  std::string lcm_url;
  std::filesystem::path vision_file;
  vision::VisionConfig vision;
  std::optional<std::filesystem::path> coils_file;
  std::optional<coil::CoilDriverConfig> coils;
  std::optional<std::filesystem::path> auth_key_file;
  double time_scale = 1.0;
  std::optional<SimTable> sim;  // empty: a real table
  sim::SimParams sim_params;    // max_angular_speed is the executor's
  PlannerSettings planner;
  ExecutorSettings executor;
  Supervision supervision;

  /// The lab's cubes: the tag table's types, in cube order.
  std::vector<CubeType> cube_types() const;
  const Workspace& workspace() const { return vision.pipeline.workspace; }
  double cube_radius() const { return vision.pipeline.cube_radius; }
};

/// Reads and checks a lab configuration and the files it names.
LabConfig read_lab_config(const std::filesystem::path& path);

/// The physics of the simulated table: its own parameters (or the planner's) with every cube's
/// scatter drawn from its seed.
sim::SimParams table_physics(const LabConfig& lab);

/// The coils' true field model of a simulated table (TrueField applied to the coil driver's).
coil::FieldModel true_field_model(const LabConfig& lab);

/// Where a simulated table's cubes start: the configured start, or a random one (with `seed`
/// instead of the configured seed, when given).
Configuration initial_configuration(const LabConfig& lab, std::optional<std::uint64_t> seed = std::nullopt);

}  // namespace mmc::lab
