#pragma once
// The subcommands of `mmc`. Each takes its arguments (after the subcommand name) and returns
// the process exit code; user errors are thrown as mmc::UserError and reported by main.

#include <string>
#include <vector>

namespace mmc::tools {

using Args = std::vector<std::string>;

int run_describe(const Args& args);
int run_vision(const Args& args);
int run_calibrate_camera(const Args& args);

}  // namespace mmc::tools
