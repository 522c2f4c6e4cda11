#pragma once
// The command tables of `mmc` and `mmc-camera`, and the main() they share.
//
// `mmc` links no image codecs or video I/O, so that it starts in a few milliseconds; the
// commands that read camera images (vision, calibrate-camera, sim-node) live in `mmc-camera`,
// installed beside it. `mmc` lists them too and runs them by exec'ing `mmc-camera` in its own
// process, so callers (and mmcd's node supervisor) never see the difference.

#include <span>
#include <string_view>

#include "tools/app/mmc/commands.hpp"

namespace mmc::tools {

struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(const Args&) = nullptr;  // null: runs in `executable`
  std::string_view executable = {};   // the program beside this one that runs it
};

/// The whole of a main(): `program --help`, `--version`, or the command argv[1] with its
/// arguments. User errors exit 2 with "error: ...", other exceptions 70.
int run_command_line(std::string_view program, std::string_view description, std::span<const Command> commands,
                     int argc, char** argv);

}  // namespace mmc::tools
