#pragma once
// Opening a serial device for the firmware link: raw 8N1, no flow control, non-blocking, with
// stale input flushed, and locked (flock, released when closed) so that a second coil driver
// cannot command the same amplifier.

#include <optional>
#include <string>
#include <variant>

#include "coil_driver/byte_stream.hpp"

namespace mmc::coil {

/// True for the baud rates termios offers (9600 ... 4000000).
bool is_supported_baud(int baud);

/// The open device, or the reason it could not be opened (naming the device). A missing device
/// is an expected state of a link that reconnects, so this does not throw.
std::variant<ByteStream, std::string> open_serial_port(const std::string& device, int baud);

}  // namespace mmc::coil
