#pragma once
// Fitting the simulator to a table: the physics parameters that make the simulated cubes move
// as the camera saw the real ones move under the field the coils were told to make.
//
// A fit problem is a start (the tracked state when the motions began, at rest), the field
// commands in time, and the tracked poses in time. For candidate parameters the simulator runs
// from the start under the commanded field (each command held until the next, one step at a
// time) and its cube positions are compared with the tracked ones at the observation times;
// the fit minimises the sum of squared differences (r_C) with NLopt's BOBYQA, a derivative-free
// optimiser with bounds, over each parameter's logarithm (the nominal friction fraction as it
// is), and finishes with Levenberg–Marquardt steps on a secant Jacobian (finite differences wide
// enough to step over the kinks a join a step earlier makes). Uncertainty comes from the
// Gauss–Newton approximation at the optimum: the covariance σ²(JᵀJ)⁻¹ of the fitted values, σ²
// the residual variance, J that Jacobian. It is local: on the benchmark's synthetic tables
// (build/tools/mmc_calibration_bench) the errors seen were up to about twice it.
//
// What a camera can tell apart: motions this slow are quasi-static, so the pivot step fixes
// the nominal friction fraction, and the pull of two nearby cubes the magnet strength against
// the friction rate (slow pulls go at strength / rate: fitted together, the optimiser searches
// that ratio and the rate). The friction rate alone shows only where a cube's inertia does, in
// the last fast moments of a pull before the join, so it needs whole pulls in the log; the
// alignment stiffness and the angular drag set time constants of tens of milliseconds under a
// field turning this slowly, which frames 100 ms apart barely see.
// Their intervals say so (a wide interval is an unidentified parameter, not a measured one).
//
// The start is one tracked frame, as noisy as any, and a slow pull's duration goes with the
// fifth power of the distance it starts from: a start 0.05 r_C off moves a fitted strength by
// several percent. So each cube's start position is fitted too, beside the parameters, and the
// parameters' intervals allow for it.

#include <optional>
#include <string>
#include <vector>

#include "core/configuration.hpp"
#include "sim/sim_params.hpp"

namespace mmc::calibration {

struct CommandedField {
  double time = 0.0;  // lab s from the start of the problem
  FieldState field;
};

struct TrackedPoses {
  double time = 0.0;                         // lab s from the start of the problem
  std::vector<std::optional<Vec2>> cubes;    // m, per cube; none when the camera missed it
};

struct FitProblem {
  Configuration start;
  std::vector<CommandedField> commands;  // by time
  std::vector<TrackedPoses> observations;  // by time
};

/// The parameters a fit may vary.
enum class FitParameter { kNominalFraction, kFrictionRate, kMagnetStrength, kAlignmentStiffness, kAngularRate };
std::string_view to_string(FitParameter p);  // "friction.nominal_fraction", ...
std::optional<FitParameter> parse_fit_parameter(std::string_view text);
double value_of(const sim::SimParams& params, FitParameter p);

struct FittedValue {
  FitParameter parameter;
  double start = 0.0;
  double fitted = 0.0;
  /// Of `fitted`, in its unit, from the curvature at the optimum; infinite when unidentified.
  /// Local: it does not see other minima as good (see `plausible`).
  double standard_error = 0.0;
  /// The values on a grid across the parameter's range (the others held at the fit) whose sum
  /// of squares is within 10 % of the fit's: wide when the data do not tell the value.
  double plausible_low = 0.0;
  double plausible_high = 0.0;
};

struct FitResult {
  sim::SimParams params;            // the start parameters with the fitted values
  std::vector<FittedValue> values;
  double rms_start = 0.0;           // r_C, per tracked coordinate
  double rms_fitted = 0.0;
  /// How far the fit moved a cube's tracked start, at most (r_C).
  double start_shift = 0.0;
  int residuals = 0;
  int evaluations = 0;
};

struct FitOptions {
  std::vector<FitParameter> parameters = {FitParameter::kNominalFraction, FitParameter::kMagnetStrength,
                                          FitParameter::kFrictionRate};
  /// Simulations of the parameter search (the grids and BOBYQA).
  int max_evaluations = 300;
  /// Fit each cube's start position with the parameters (within `start_bound` r_C of the
  /// tracked one), from a first guess: its mean residual over the first `start_window_s` lab
  /// seconds; at most `start_evaluations` more simulations. Kept only when it fits better.
  bool fit_start = true;
  double start_bound = 0.3;
  double start_window_s = 1.0;
  int start_evaluations = 400;
  /// Levenberg–Marquardt iterations that finish the fit (each 2 simulations per fitted value).
  int polish_iterations = 6;
};

/// The residuals (r_C, x and y of every tracked cube at every observation) of `params`.
std::vector<double> residuals(const FitProblem& problem, const sim::SimParams& params);

/// Fits `options.parameters` from `start`. Throws UserError for an empty problem.
FitResult fit_sim_params(const FitProblem& problem, const sim::SimParams& start, const FitOptions& options = {});

/// How far (r_C) one cube alone walks per pivot-walking cycle at angle `alpha` under `params`.
double single_cube_step(const sim::SimParams& params, double alpha);

}  // namespace mmc::calibration
