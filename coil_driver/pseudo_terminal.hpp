#pragma once
// A pseudo-terminal through which the firmware emulator looks like a serial device.
//
// The emulator holds the master side; a host opens the slave like any serial port. The
// terminal keeps one slave descriptor open itself: the line stays raw across host reconnects
// and reading the master does not fail while no host is attached. An optional symbolic link
// gives the slave a stable name (the /dev/pts number changes from run to run); it is removed
// again with the terminal, which is how a test "pulls the cable".

#include <filesystem>
#include <string>

#include "coil_driver/byte_stream.hpp"

namespace mmc::coil {

class PseudoTerminal {
 public:
  /// Opens a new raw pseudo-terminal; with a non-empty `link`, points that path at the slave
  /// (replacing an existing symbolic link, refusing to replace anything else). Throws
  /// UserError when the system has no free pseudo-terminal or the link cannot be made.
  explicit PseudoTerminal(std::filesystem::path link = {});
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  /// The path a host opens: the link when there is one, else the /dev/pts device.
  std::string device_path() const;
  const std::string& slave_path() const { return slave_path_; }
  /// The master side, for the emulator.
  ByteStream& master() { return master_; }

 private:
  ByteStream master_;
  ByteStream slave_keepalive_;
  std::string slave_path_;
  std::filesystem::path link_;
};

}  // namespace mmc::coil
