// How well mmc calibrate-sim recovers known physics: three synthetic tables play the
// calibration routine under a camera with 0.05 r_C of noise (by default); the fit starts from the
// defaults. Every table is seen with the same camera seed, so their errors share its noise.
// Prints, per table, the true and fitted parameters with their errors, the residuals, the
// pivot step the fitted model predicts against the true table's, and CPU time beside wall time.
// Usage: mmc_calibration_bench [ROUNDS] [NOISE_RC] [CAMERA_SEED]

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include "tools/analysis/calibration/calibration_routine.hpp"
#include "tools/analysis/calibration/log_fit_problem.hpp"
#include "tools/analysis/calibration/sim_fit.hpp"
#include "tools/analysis/calibration/synthetic_log.hpp"

namespace {

using namespace mmc;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Five cubes of the example lab (1 mm radius, 42 x 34 mm), all turned to the field: two pairs
// 3.0 and 3.4 r_C apart on its axis, which pull together while the routine waits (pulls from two
// distances), and one alone.
Configuration calibration_start() {
  Configuration c;
  c.workspace = {0.042, 0.034};
  c.cube_radius = 0.001;
  const double phi = 0.3;
  c.field = {phi, Elevation::kNeutral};
  const Vec2 north(-std::sin(phi), std::cos(phi));
  const auto at = [&](CubeType t, Vec2 p) { c.cubes.push_back({t, {p, phi}, std::nullopt}); };
  at(CubeType::kRed, {0.012, 0.010});
  at(CubeType::kBlue, Vec2(0.012, 0.010) + 3.0e-3 * north);
  at(CubeType::kRed, {0.028, 0.012});
  at(CubeType::kBlue, Vec2(0.028, 0.012) + 3.4e-3 * north);
  at(CubeType::kRed, {0.020, 0.024});
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 3;
  const double noise = argc > 2 ? std::atof(argv[2]) : 0.05;  // r_C, per axis
  const auto camera_seed = static_cast<std::uint64_t>(argc > 3 ? std::atoll(argv[3]) : 3);
  struct Table {
    const char* name;
    double nominal_fraction, strength, rate;
  };
  const Table tables[] = {{"reference friction", 0.35, 2.0, 10.0}, {"strong, sticky", 0.15, 3.0, 15.0}, {"weak, slippery", 0.25, 1.2, 7.0}};
  const std::filesystem::path log = std::filesystem::temp_directory_path() / "mmc_calibration_bench.lcm";
  constexpr double kAlpha = radians(40.0);
  std::printf("calibration routine of %d rounds, 5 cubes, camera at 10 Hz with %.3g r_C noise per axis (seed %llu); fit from the defaults\n",
              rounds, noise, static_cast<unsigned long long>(camera_seed));
  for (const Table& t : tables) {
    sim::SimParams truth;
    truth.friction.nominal_fraction = t.nominal_fraction;
    truth.magnet.strength = t.strength;
    truth.friction.rate = t.rate;
    calibration::write_synthetic_log(log, calibration_start(), calibration::calibration_routine(7, rounds), truth, {10.0, noise * 1e-3, camera_seed});
    const calibration::FitProblem problem = calibration::fit_problem_from_log(log);
    const double c0 = cpu_seconds();
    const auto w0 = std::chrono::steady_clock::now();
    const calibration::FitResult fit = calibration::fit_sim_params(problem, {});
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    const double cpu = cpu_seconds() - c0;
    std::printf("\n== table \"%s\": %d simulations, %.1f s CPU (%.1f s wall)\n", t.name, fit.evaluations, cpu, wall);
    const auto rms = [&](const sim::SimParams& params, bool true_start = false) {
      double s = 0;
      calibration::FitProblem from = problem;
      if (true_start) from.start.cubes = calibration_start().cubes;
      const auto r = calibration::residuals(from, params);
      for (const double v : r) s += v * v;
      return std::sqrt(s / static_cast<double>(r.size()));
    };
    sim::SimParams doubled = truth;
    doubled.magnet.strength *= 2.0;
    doubled.friction.rate *= 2.0;
    sim::SimParams stronger = truth;
    stronger.magnet.strength *= 1.1;
    std::printf("   residual RMS %.4f r_C from the defaults, %.6f fitted; at the truth %.4f, with its strength and friction "
                "rate both doubled %.4f, with its strength alone 10%% higher %.4f\n",
                fit.rms_start, fit.rms_fitted, rms(truth), rms(doubled), rms(stronger));
    std::printf("   the truth from the true start (the camera's noise alone): %.6f\n", rms(truth, true));
    std::printf("   %-26s %10s %10s %8s %12s   %s\n", "parameter", "true", "fitted", "error", "std. error", "plausible");
    for (const calibration::FittedValue& v : fit.values) {
      const double true_value = calibration::value_of(truth, v.parameter);
      std::printf("   %-26s %10.4g %10.4g %7.1f%% %12.3g   %.3g .. %.3g\n", std::string(calibration::to_string(v.parameter)).c_str(),
                  true_value, v.fitted, 100.0 * (v.fitted - true_value) / true_value, v.standard_error, v.plausible_low,
                  v.plausible_high);
    }
    const double ratio_true = t.strength / t.rate;
    const double ratio_fit = fit.params.magnet.strength / fit.params.friction.rate;
    std::printf("   %-26s %10.4g %10.4g %7.1f%%\n", "strength / friction rate", ratio_true, ratio_fit,
                100.0 * (ratio_fit - ratio_true) / ratio_true);
    const double step_true = calibration::single_cube_step(truth, kAlpha);
    const double step_fit = calibration::single_cube_step(fit.params, kAlpha);
    const double step_default = calibration::single_cube_step({}, kAlpha);
    std::printf("   pivot step at 40 deg: true %.4f r_C, fitted model %.4f (%+.1f%%), default model %.4f (%+.1f%%)\n", step_true,
                step_fit, 100.0 * (step_fit - step_true) / step_true, step_default, 100.0 * (step_default - step_true) / step_true);
    std::fflush(stdout);  // a table at a time, also into a file
  }
  std::filesystem::remove(log);
  return 0;
}
