// mmc: the lab's command line. `mmc <command> [args]`; `mmc <command> --help` for each.

#include <algorithm>
#include <exception>
#include <iostream>
#include <string_view>

#include "core/error.hpp"
#include "tools/cli/arg_parser.hpp"
#include "tools/mmc/commands.hpp"
#include "tools/mmc/version.hpp"

namespace {

struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(const mmc::tools::Args&);
};

constexpr Command kCommands[] = {
    {"describe", "size, colours, validity, pivot axis and walk of a target polyomino",
     mmc::tools::run_describe},
    {"simulate", "run field motions on a configuration in the simulator", mmc::tools::run_simulate},
    {"connect", "plan the join of two faces of two structures (local planner)", mmc::tools::run_connect},
    {"plan", "plan the assembly of a target polyomino (global planner)", mmc::tools::run_plan},
    {"generate", "random targets, random initial configurations and named shapes as JSON",
     mmc::tools::run_generate},
    {"tcsa", "size of a target's two-cut sub-assembly graph, and its two-cuts",
     mmc::tools::run_tcsa},
    {"render", "draw a configuration as a PNG picture", mmc::tools::run_render},
    {"coil-driver", "LCM node: field commands to safe coil currents", mmc::tools::run_coil_driver},
    {"coil-emulator", "emulate the coil amplifier firmware on a pseudo-terminal", mmc::tools::run_coil_emulator},
    {"calibrate-coils", "fit the coil field model to recorded samples", mmc::tools::run_calibrate_coils},
    {"vision", "the vision node: AprilTag tracking from camera frames to MMC_STATE", mmc::tools::run_vision},
    {"calibrate-camera", "fit the camera-to-table calibration to reference tags in a frame",
     mmc::tools::run_calibrate_camera},
    {"experiment", "plan the instances of an experiment suite into a JSON Lines file", mmc::tools::run_experiment},
    {"report", "tables and charts (markdown, PNG) of experiment results", mmc::tools::run_report},
    {"sim-node", "LCM node: the simulated table, its cubes and its camera", mmc::tools::run_sim_node},
    {"goal", "ask the lab's running mmcd to assemble a target (signed with the lab's key)", mmc::tools::run_goal},
    {"record", "record LCM messages into an LCM event log", mmc::tools::run_record},
    {"replay", "publish an LCM event log again", mmc::tools::run_replay},
    {"log-summary", "channels, plans and tracked states of an LCM event log", mmc::tools::run_log_summary},
    {"calibrate-sim", "fit the simulator's physics to a recorded run", mmc::tools::run_calibrate_sim},
    {"calibration-routine", "write the motions of the calibration routine", mmc::tools::run_calibration_routine},
};

void print_usage(std::ostream& out) {
  out << "usage: mmc <command> [arguments]   (mmc <command> --help for details)\n\n"
         "Magnetic modular cubes: simulate, plan and run assembly.\n\ncommands:\n";
  std::size_t width = std::string_view("--version").size();
  for (const Command& c : kCommands) width = std::max(width, c.name.size());
  const auto line = [&](std::string_view name, std::string_view summary) {
    out << "  " << name << std::string(width + 2 - name.size(), ' ') << summary << "\n";
  };
  for (const Command& c : kCommands) line(c.name, c.summary);
  out << "\n";
  line("--version", "print the version");
}

}  // namespace

int main(int argc, char** argv) {
  const mmc::tools::Args all(argv + 1, argv + argc);
  if (all.empty() || all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
    print_usage(std::cout);
    return all.empty() ? mmc::cli::kExitUsage : mmc::cli::kExitOk;
  }
  if (all[0] == "--version") {
    std::cout << "mmc " << mmc::tools::kVersion << "\n";
    return mmc::cli::kExitOk;
  }
  for (const Command& c : kCommands) {
    if (all[0] != c.name) continue;
    try {
      return c.run(mmc::tools::Args(all.begin() + 1, all.end()));
    } catch (const mmc::UserError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return mmc::cli::kExitUsage;
    } catch (const std::exception& e) {
      std::cerr << "internal error in mmc " << c.name << ": " << e.what() << "\n";
      return mmc::cli::kExitInternal;
    }
  }
  std::cerr << "mmc: unknown command \"" << all[0] << "\"\n\n";
  print_usage(std::cerr);
  return mmc::cli::kExitUsage;
}
