#pragma once
// The firmware emulator on a pseudo-terminal: a device a host opens like a serial port. Used
// by `mmc coil-emulator --pty`, by the coil driver's "emulator" backend, and by the tests.

#include <filesystem>
#include <string>

#include "coil_driver/firmware_emulator.hpp"
#include "coil_driver/pseudo_terminal.hpp"

namespace mmc::coil {

class PtyEmulator {
 public:
  /// Opens the terminal (see PseudoTerminal for `link`); throws UserError when it cannot.
  PtyEmulator(EmulatorSettings settings, std::filesystem::path link, double now);

  /// Reads what the host sent, advances the emulator to `now` and writes its answers.
  void service(double now);
  /// Blocks until the host sends something or `timeout_ms` passes.
  void wait(int timeout_ms) { terminal_.master().wait_readable(timeout_ms); }

  /// The path a host opens (the link, when there is one).
  std::string device_path() const { return terminal_.device_path(); }
  /// The terminal device itself (/dev/pts/N).
  const std::string& terminal_path() const { return terminal_.slave_path(); }
  const FirmwareEmulator& device() const { return device_; }

 private:
  PseudoTerminal terminal_;
  FirmwareEmulator device_;
};

}  // namespace mmc::coil
