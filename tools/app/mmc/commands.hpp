#pragma once
// The subcommands of `mmc`. Each takes its arguments (after the subcommand name) and returns
// the process exit code; user errors are thrown as mmc::UserError and reported by main.

#include <string>
#include <vector>

namespace mmc::tools {

using Args = std::vector<std::string>;

int run_describe(const Args& args);
int run_check(const Args& args);
int run_view(const Args& args);
int run_simulate(const Args& args);
int run_connect(const Args& args);
int run_plan(const Args& args);
int run_generate(const Args& args);
int run_tcsa(const Args& args);
int run_render(const Args& args);
int run_coil_driver(const Args& args);
int run_coil_emulator(const Args& args);
int run_calibrate_coils(const Args& args);
int run_vision(const Args& args);
int run_calibrate_camera(const Args& args);
int run_experiment(const Args& args);
int run_report(const Args& args);
int run_study(const Args& args);
int run_sim_node(const Args& args);
int run_goal(const Args& args);
int run_record(const Args& args);
int run_replay(const Args& args);
int run_log_summary(const Args& args);
int run_log_export(const Args& args);
int run_log_plot(const Args& args);
int run_calibrate_sim(const Args& args);
int run_calibration_routine(const Args& args);

}  // namespace mmc::tools
