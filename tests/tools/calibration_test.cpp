// Fitting the simulator to a recorded run: known physics recovered from a synthetic log, and
// mmc calibrate-sim (tools/app/mmc/calibrate_sim_command.cpp) end to end with bad input. How well
// every parameter is recovered is measured by a benchmark, not here:
// tools/analysis/calibration/bench/calibration_bench.cpp (build/tools/mmc_calibration_bench).

#include <algorithm>
#include <cmath>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "sim/sim_params.hpp"
#include "tests/support/mmc_command.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/analysis/calibration/calibration_routine.hpp"
#include "tools/analysis/calibration/log_fit_problem.hpp"
#include "tools/analysis/calibration/sim_fit.hpp"
#include "tools/analysis/calibration/synthetic_log.hpp"

namespace mmc::calibration {
namespace {

using ::testing::HasSubstr;

// Two cubes 3.2 r_C apart north–south (they pull together) and one alone, 1 mm cubes.
Configuration start() {
  Configuration c;
  c.workspace = {0.042, 0.034};
  c.cube_radius = 0.001;
  c.cubes = {{CubeType::kRed, {{0.012, 0.012}, 0.0}, std::nullopt},
             {CubeType::kBlue, {{0.012, 0.0152}, 0.0}, std::nullopt},
             {CubeType::kRed, {{0.028, 0.014}, 0.0}, std::nullopt}};
  return c;
}

TEST(CalibrationRoutine, IsSeededAndWalksBothWays) {
  const std::vector<Motion> a = calibration_routine(4, 2);
  EXPECT_EQ(a, calibration_routine(4, 2));
  EXPECT_NE(a, calibration_routine(5, 2));
  int left = 0, right = 0;
  for (const Motion& m : a) {
    if (const auto* w = std::get_if<PivotWalk>(&m)) (w->alpha > 0 ? left : right) += w->cycles;
  }
  EXPECT_EQ(left, 8);
  EXPECT_EQ(right, 8);
}

// The literature's friction on the table (nominal fraction 0.35 against the default 0.02): a
// short routine under a noisy camera recovers it, and with it the pivot step.
TEST(SimFit, RecoversTheNominalFrictionFractionOfASyntheticTable) {
  const testing::TempDir dir;
  const auto log = dir.path() / "run.lcm";
  sim::SimParams truth;
  truth.friction.nominal_fraction = 0.35;
  write_synthetic_log(log, start(), calibration_routine(2, 1), truth, {10.0, 5e-5, 4});
  const FitProblem problem = fit_problem_from_log(log);
  EXPECT_EQ(problem.start.cubes.size(), 3u);
  EXPECT_GT(problem.observations.size(), 200u);
  FitOptions options;
  options.parameters = {FitParameter::kNominalFraction};
  options.max_evaluations = 60;
  options.fit_start = false;
  const FitResult fit = fit_sim_params(problem, {}, options);
  ASSERT_EQ(fit.values.size(), 1u);
  EXPECT_NEAR(fit.values[0].fitted, 0.35, 0.035);
  EXPECT_LT(fit.rms_fitted, 0.2 * fit.rms_start);
  EXPECT_LT(fit.rms_fitted, 0.15);  // about the camera's noise, r_C
  constexpr double kAlpha = radians(40.0);
  const double step = single_cube_step(truth, kAlpha);
  EXPECT_NEAR(single_cube_step(fit.params, kAlpha), step, 0.03 * step);
  EXPECT_GT(std::abs(single_cube_step({}, kAlpha) - step), 0.3 * step);  // the default model is far off
}

// A pull's duration goes with the fifth power of the distance it starts from, so the noise of the
// tracked start would pass into the magnet strength: fitted with the start, the strength of a
// weak table (60 % of the default) comes out within a few percent from a short log of one pair.
TEST(SimFit, FitsTheStartSoThatItsNoiseDoesNotPassIntoTheStrength) {
  const testing::TempDir dir;
  const auto log = dir.path() / "run.lcm";
  Configuration pair = start();
  pair.cubes.pop_back();
  pair.cubes[1].pose.position = pair.cubes[0].pose.position + Vec2(0.0, 3.0e-3);
  sim::SimParams truth;
  truth.magnet.strength = 1.2;
  const std::vector<Motion> motions = {Wait{kPullWait}, Rotate{radians(60.0)}, PivotWalk{radians(40.0), 3}};
  write_synthetic_log(log, pair, motions, truth, {10.0, 5e-5, 6});
  const FitProblem problem = fit_problem_from_log(log);
  FitOptions options;
  options.parameters = {FitParameter::kMagnetStrength};
  options.max_evaluations = 40;
  options.start_evaluations = 60;
  options.polish_iterations = 3;
  const FitResult with_start = fit_sim_params(problem, {}, options);
  ASSERT_EQ(with_start.values.size(), 1u);
  EXPECT_NEAR(with_start.values[0].fitted, 1.2, 0.05 * 1.2);
  EXPECT_GT(with_start.start_shift, 0.0);  // moved by about the camera's noise (0.05 r_C per axis)
  EXPECT_LT(with_start.start_shift, 0.3);
  EXPECT_LT(with_start.rms_fitted, 0.06);  // the camera's noise, r_C
  EXPECT_TRUE(std::isfinite(with_start.values[0].standard_error));
  // From the tracked start as it is, the same fit is far off (about 30 % here).
  options.fit_start = false;
  EXPECT_GT(std::abs(fit_sim_params(problem, {}, options).values.at(0).fitted - 1.2), 0.1 * 1.2);
}

// Read back from a noiseless log, the problem is the run itself: the truth's parameters replay
// every tracked pose exactly (the start, the commands' times and the observations' line up).
TEST(SimFit, TheTruthReplaysANoiselessLogExactly) {
  const testing::TempDir dir;
  const auto log = dir.path() / "run.lcm";
  sim::SimParams truth;
  truth.friction.nominal_fraction = 0.2;
  truth.magnet.strength = 1.2;
  write_synthetic_log(log, start(), calibration_routine(2, 1), truth, {10.0, 0.0, 4});
  const FitProblem problem = fit_problem_from_log(log);
  const std::vector<double> r = residuals(problem, truth);
  ASSERT_FALSE(r.empty());
  EXPECT_LT(*std::max_element(r.begin(), r.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }), 1e-9);
  EXPECT_GT(std::abs(residuals(problem, {}).front()) + std::abs(residuals(problem, {}).back()), 0.01);
}

TEST(SimFit, ALogWithoutMotionsIsRefused) {
  const testing::TempDir dir;
  const auto log = dir.path() / "still.lcm";
  write_synthetic_log(log, start(), {}, {}, {});
  try {
    fit_problem_from_log(log);
    FAIL() << "fitted a log in which the field never moves";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the field never moves"));
  }
}

TEST(MmcCalibrateSim, WritesTheFittedParametersAndRejectsBadInput) {
  const testing::TempDir dir;
  const auto log = dir.path() / "run.lcm";
  sim::SimParams truth;
  truth.friction.nominal_fraction = 0.3;
  write_synthetic_log(log, start(), calibration_routine(2, 1), truth, {10.0, 5e-5, 5});
  const auto out = dir.path() / "fitted.json";
  const auto r = testing::run_mmc({"calibrate-sim", log.string(), "--out", out.string(), "--fit",
                                   "friction.nominal_fraction", "--max-evaluations", "40", "--start-evaluations", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("friction.nominal_fraction"));
  EXPECT_THAT(r.out, HasSubstr("tracked start fitted too"));
  EXPECT_THAT(r.out, HasSubstr("residual RMS per coordinate"));
  EXPECT_NEAR(sim::read_sim_params_file(out).friction.nominal_fraction, 0.3, 0.03);
  const auto bad = testing::run_mmc({"calibrate-sim", log.string(), "--out", out.string(), "--fit", "friction.colour"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("unknown parameter \"friction.colour\""));
  std::ofstream(dir.path() / "junk.lcm") << "not a log";
  EXPECT_EQ(testing::run_mmc({"calibrate-sim", (dir.path() / "junk.lcm").string(), "--out", out.string()}).exit_code, 2);
}

}  // namespace
}  // namespace mmc::calibration
