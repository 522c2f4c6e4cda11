// mmcd: the lab control daemon. Thin: parse the arguments, enter the private network if asked,
// run the daemon (tools/lab/daemon/daemon.hpp).

#include <exception>
#include <filesystem>
#include <iostream>

#include "core/json_io.hpp"
#include "core/version.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "tools/lab/daemon/daemon.hpp"
#include "tools/lab/process/private_network.hpp"

namespace {

int run(const std::vector<std::string>& args) {
  using namespace mmc;
  cli::ArgParser p("mmcd", "The lab control daemon: runs the lab's nodes (simulated table, coil driver, vision) and "
                           "the closed loop from the tracked cubes to field commands, planning goals and replanning "
                           "when the world departs from the plan.");
  p.add_required_option("--config", "LAB.json", "lab configuration (see tools/examples/lab/sim_lab.json)");
  p.add_option("--goal", "TARGET.json", "assemble this target (goals also come as goal_t on MMC_GOAL)");
  p.add_option("--run-motions", "M.json", "instead of a goal, play these motions open loop once the cubes are "
                                          "still (the calibration routine of mmc calibration-routine, recorded "
                                          "with --record for mmc calibrate-sim)");
  p.add_flag("--exit-when-done", "stop once the goal is assembled (or its run played) or has failed");
  p.add_option("--timeout", "S", "stop after S wall-clock seconds");
  p.add_option("--record", "DIR", "record DIR/lab.lcm (every message), DIR/truth.mp4, DIR/result.json, DIR/logs/");
  p.add_option("--seed", "N", "random start seed of the simulated table, instead of the lab's");
  p.add_flag("--private-network", "run the whole lab in a private network namespace (loopback only)");
  p.add_option("--mmc", "PATH", "the mmc executable the nodes run (default: next to mmcd)");
  p.add_flag("--version", "print the version and exit");
  p.set_epilog(
      "Exit codes: 0 stopped by SIGINT/SIGTERM with every node stopped cleanly, or the goal assembled or\n"
      "its run played (--exit-when-done); 1 the goal failed, the time limit passed or a node failed; 2 bad\n"
      "input.\n"
      "On SIGINT/SIGTERM the field commands stop, the coil driver ramps the coils to zero, and every\n"
      "node is stopped and waited for.");
  if (args.size() == 1 && args[0] == "--version") {  // needs no --config
    std::cout << "mmcd " << mmc_version() << "\n";
    return cli::kExitOk;
  }
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  if (p.flag("--private-network")) {
    // First: every thread and child of the daemon lives in the namespace.
    if (const auto why = process::enter_private_network()) throw UserError("mmcd: --private-network: " + *why);
  }
  const lab::LabConfig lab = lab::read_lab_config(p.get("--config"));
  mmcd::DaemonOptions options;
  if (p.has("--goal") && p.has("--run-motions")) throw cli::UsageError("mmcd: give --goal or --run-motions, not both");
  if (p.has("--run-motions")) {
    mmcd::Goal run;
    run.run = read_motions_file(p.get("--run-motions"));
    if (run.run.empty()) throw UserError("mmcd: " + p.get("--run-motions") + " holds no motions");
    run.target.name = std::filesystem::path(p.get("--run-motions")).stem().string();
    options.goal = std::move(run);
  }
  if (p.has("--goal")) {
    mmcd::Goal goal;
    goal.target = read_target_file(p.get("--goal"));
    if (goal.target.name.empty()) goal.target.name = std::filesystem::path(p.get("--goal")).stem().string();
    goal.planner = lab.planner;
    options.goal = goal;
  }
  options.exit_when_done = p.flag("--exit-when-done");
  if (p.has("--timeout")) {
    options.timeout_s = p.get_double("--timeout");
    if (!(*options.timeout_s > 0.0)) throw cli::UsageError("mmcd: --timeout must be positive");
  }
  if (p.has("--record")) options.record_dir = std::filesystem::absolute(p.get("--record"));
  if (p.has("--seed")) {
    const long long seed = p.get_int("--seed");
    if (seed < 0) throw cli::UsageError("mmcd: --seed expects a seed >= 0");
    options.seed = static_cast<std::uint64_t>(seed);
  }
  options.mmc_binary = p.has("--mmc") ? std::filesystem::path(p.get("--mmc"))
                                      : std::filesystem::read_symlink("/proc/self/exe").parent_path() / "mmc";
  return mmcd::run_daemon(lab, options, std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const mmc::UserError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return mmc::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "internal error in mmcd: " << e.what() << "\n";
    return mmc::cli::kExitInternal;
  }
}
