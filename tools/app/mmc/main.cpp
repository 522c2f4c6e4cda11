// mmc: the lab's command line. `mmc <command> [args]`; `mmc <command> --help` for each.

#include "tools/app/mmc/camera_commands.hpp"
#include "tools/app/mmc/command_table.hpp"

namespace {

using namespace mmc::tools;

constexpr Command kCommands[] = {
    {"describe", "size, colours, validity, pivot axis and walk of a target polyomino", run_describe},
    {"check", "validate mmc JSON files against the project's schema and readers", run_check},
    {"simulate", "run field motions on a configuration in the simulator", run_simulate},
    {"connect", "plan the join of two faces of two structures (local planner)", run_connect},
    {"plan", "plan the assembly of a target polyomino (global planner)", run_plan},
    {"generate", "random targets, random initial configurations and named shapes as JSON", run_generate},
    {"tcsa", "size of a target's two-cut sub-assembly graph, and its two-cuts", run_tcsa},
    {"render", "draw a configuration as a PNG picture", run_render},
    {"coil-driver", "LCM node: field commands to safe coil currents", run_coil_driver},
    {"coil-emulator", "emulate the coil amplifier firmware on a pseudo-terminal", run_coil_emulator},
    {"calibrate-coils", "fit the coil field model to recorded samples", run_calibrate_coils},
    kVisionCommand,
    kCalibrateCameraCommand,
    {"experiment", "plan the instances of an experiment suite into a JSON Lines file", run_experiment},
    {"report", "tables and charts (markdown, PNG) of experiment results", run_report},
    {"study", "which parameters make assembly hard: intervals and regressions on instance features", run_study},
    kSimNodeCommand,
    {"goal", "ask the lab's running mmcd to assemble a target (signed with the lab's key)", run_goal},
    {"record", "record LCM messages into an LCM event log", run_record},
    {"replay", "publish an LCM event log again", run_replay},
    {"view", "serve a live view of a running lab to a browser", run_view},
    {"log-summary", "channels, plans and tracked states of an LCM event log", run_log_summary},
    {"log-export", "an LCM event log as CSV or JSON Lines tables, one per channel", run_log_export},
    {"log-plot", "the timeline of a recorded run as SVG: field, coils, cubes, plans", run_log_plot},
    {"calibrate-sim", "fit the simulator's physics to a recorded run", run_calibrate_sim},
    {"calibration-routine", "write the motions of the calibration routine", run_calibration_routine},
};

}  // namespace

int main(int argc, char** argv) {
  return run_command_line("mmc", "Magnetic modular cubes: simulate, plan and run assembly.", kCommands, argc, argv);
}
