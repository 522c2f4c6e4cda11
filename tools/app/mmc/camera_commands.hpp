#pragma once
// The commands that run in `mmc-camera` (tools/app/mmc/command_table.hpp says why), as `mmc`
// lists them: the same names and summaries in both programs' tables.

#include "tools/app/mmc/command_table.hpp"

namespace mmc::tools {

inline constexpr std::string_view kCameraProgram = "mmc-camera";

inline constexpr Command kVisionCommand{
    "vision", "the vision node: AprilTag tracking from camera frames to MMC_STATE", nullptr, kCameraProgram};
inline constexpr Command kCalibrateCameraCommand{
    "calibrate-camera", "fit the camera-to-table calibration to reference tags in a frame", nullptr, kCameraProgram};
inline constexpr Command kSimNodeCommand{
    "sim-node", "LCM node: the simulated table, its cubes and its camera", nullptr, kCameraProgram};

/// `command` run here rather than exec'd: for mmc-camera's own table.
constexpr Command run_here(Command command, int (*run)(const Args&)) {
  command.run = run;
  command.executable = {};
  return command;
}

}  // namespace mmc::tools
