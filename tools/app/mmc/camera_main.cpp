// mmc-camera: the mmc commands that read and write camera images. `mmc` runs them here.

#include "tools/app/mmc/camera_commands.hpp"
#include "tools/app/mmc/command_table.hpp"

namespace {

using namespace mmc::tools;

constexpr Command kCommands[] = {
    run_here(kVisionCommand, run_vision),
    run_here(kCalibrateCameraCommand, run_calibrate_camera),
    run_here(kSimNodeCommand, run_sim_node),
};

}  // namespace

int main(int argc, char** argv) {
  return run_command_line("mmc-camera", "The mmc commands that handle camera images (mmc runs them here).",
                          kCommands, argc, argv);
}
