// mmc calibrate-sim RUN.lcm --out sim.json: fit the simulator's physics to a recorded run.

#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/file_format.hpp"
#include "core/json_io.hpp"
#include "tools/analysis/calibration/calibration_routine.hpp"
#include "tools/analysis/calibration/log_fit_problem.hpp"
#include "tools/analysis/calibration/sim_fit.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/app/mmc/robustness_options.hpp"

namespace mmc::tools {

int run_calibrate_sim(const Args& args) {
  cli::ArgParser p("mmc calibrate-sim",
                   "Fit the simulator's physics to a recorded lab run (best a run of the calibration routine, "
                   "mmcd --run-motions): the field commands sent (MMC_FIELD_CMD) against the poses the vision "
                   "node tracked (MMC_STATE), with the simulator in the loop and NLopt's BOBYQA. Prints each "
                   "parameter with its standard error and the residuals before and after, and writes the "
                   "fitted parameters as a simulator parameter file.");
  p.add_positional("RUN.lcm", "the recorded run", true);
  p.add_required_option("--out", "SIM.json", "write the fitted simulator parameters");
  p.add_option("--params", "SIM.json", "parameters to start from (the defaults otherwise)");
  p.add_option("--fit", "LIST", "parameters to fit: friction.nominal_fraction, friction.rate, magnet.strength, "
                                "alignment.stiffness, friction.angular_rate",
               "friction.nominal_fraction,magnet.strength,friction.rate");
  p.add_option("--time-scale", "S", "lab seconds per wall second of the recorded lab (its time_scale)", "1",
               cli::Range::above_up_to(0, 1000));
  p.add_option("--max-evaluations", "N", "simulations the parameter search may run", "300", cli::Range::between(1, 100000));
  p.add_option("--start-evaluations", "N", "simulations fitting the tracked start with the parameters may add (0: keep the tracked start)",
               "400", cli::Range::between(0, 100000));
  if (!p.parse(args, std::cout)) return cli::kExitOk;

  calibration::FitOptions options;
  options.parameters.clear();
  for (const std::string& name : split_list(p.get("--fit"), "--fit")) {
    const auto parameter = calibration::parse_fit_parameter(name);
    if (!parameter) throw cli::UsageError("--fit: unknown parameter \"" + name + "\"");
    options.parameters.push_back(*parameter);
  }
  const long long evaluations = p.get_int("--max-evaluations");
  options.max_evaluations = static_cast<int>(evaluations);
  options.start_evaluations = static_cast<int>(p.get_int("--start-evaluations"));
  options.fit_start = options.start_evaluations > 0;
  const double time_scale = p.get_double("--time-scale");
  const sim::SimParams start = p.has("--params") ? sim::read_sim_params_file(p.get("--params")) : sim::SimParams{};
  const calibration::FitProblem problem = calibration::fit_problem_from_log(p.positionals("RUN.lcm").front(), time_scale);
  const calibration::FitResult fit = calibration::fit_sim_params(problem, start, options);
  // The table's physics only: the speed limit is the lab's (executor.max_angular_speed), and a
  // lab file refuses a physics file that sets it.
  nlohmann::json fitted = sim::to_json(fit.params);
  fitted.erase("max_angular_speed");
  write_json_document(p.get("--out"), formats::kSimParams, fitted);

  std::printf("%zu cubes, %zu field commands, %zu tracked states over %.1f s of lab time; %d simulations\n",
              problem.start.cubes.size(), problem.commands.size(), problem.observations.size(),
              problem.observations.back().time, fit.evaluations);
  std::printf("residual RMS per coordinate: %.4f r_C with the start parameters, %.4f r_C fitted (%d residuals)\n",
              fit.rms_start, fit.rms_fitted, fit.residuals);
  if (options.fit_start) std::printf("tracked start fitted too: moved by up to %.3f r_C per cube\n", fit.start_shift);
  std::printf("%-28s %12s %12s %14s   %s\n", "parameter", "start", "fitted", "std. error", "plausible (residual within 10 %)");
  for (const calibration::FittedValue& v : fit.values) {
    const std::string error = std::isfinite(v.standard_error) ? std::to_string(v.standard_error) : "not identified";
    std::printf("%-28s %12.5g %12.5g %14s   %.4g .. %.4g\n", std::string(calibration::to_string(v.parameter)).c_str(), v.start,
                v.fitted, error.c_str(), v.plausible_low, v.plausible_high);
  }
  constexpr double kAlpha = radians(40.0);
  std::printf("pivot step of a single cube at 40 deg: %.4f r_C with the start parameters, %.4f r_C fitted\n",
              calibration::single_cube_step(start, kAlpha), calibration::single_cube_step(fit.params, kAlpha));
  std::printf("fitted parameters written to %s\n", p.get("--out").c_str());
  return cli::kExitOk;
}

int run_calibration_routine(const Args& args) {
  cli::ArgParser p("mmc calibration-routine",
                   "Write the calibration routine, a seeded list of motions for mmcd --run-motions: a 14 s wait "
                   "for pairs placed 3 to 3.4 r_C apart on the field's axis to pull together (place two such "
                   "pairs and a lone cube), then rotations and pivot walks in both directions.");
  p.add_option("--seed", "S", "seed of the rotations", "1");
  p.add_option("--rounds", "N", "rounds of two rotations and walks (~35 s of lab time each)", "3");
  p.add_required_option("--out", "M.json", "the motions file");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const long long seed = p.get_int("--seed");
  const long long rounds = p.get_int("--rounds");
  if (seed < 0) throw cli::UsageError("--seed must not be negative");
  if (rounds < 1 || rounds > 100) throw cli::UsageError("--rounds must be between 1 and 100");
  const std::vector<Motion> motions = calibration::calibration_routine(static_cast<std::uint64_t>(seed), static_cast<int>(rounds));
  write_json_document(p.get("--out"), formats::kMotions, to_json(motions));
  std::printf("%zu motions written to %s\n", motions.size(), p.get("--out").c_str());
  return cli::kExitOk;
}

}  // namespace mmc::tools
