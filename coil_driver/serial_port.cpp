#include "coil_driver/serial_port.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace mmc::coil {
namespace {

std::optional<speed_t> baud_constant(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    case 3000000: return B3000000;
    case 4000000: return B4000000;
    default: return std::nullopt;
  }
}

}  // namespace

bool is_supported_baud(int baud) { return baud_constant(baud).has_value(); }

std::variant<ByteStream, std::string> open_serial_port(const std::string& device, int baud) {
  const auto speed = baud_constant(baud);
  if (!speed) return device + ": unsupported baud rate " + std::to_string(baud);
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return device + ": cannot open: " + std::strerror(errno);
  ByteStream stream(fd, device);  // closes fd on every early return below
  const auto fail = [&](const char* what) { return device + ": " + what + ": " + std::strerror(errno); };
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) return fail("in use by another driver (locked)");
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) return fail("not a serial device");
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  // VMIN 1 with O_NONBLOCK: "no data" reads as EAGAIN. (With VMIN 0 a terminal reads 0 bytes,
  // which could not be told apart from the end of file of a vanished device.)
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  if (cfsetispeed(&tio, *speed) != 0 || cfsetospeed(&tio, *speed) != 0) return fail("cannot set the baud rate");
  if (tcsetattr(fd, TCSANOW, &tio) != 0) return fail("cannot configure the line");
  tcflush(fd, TCIFLUSH);
  return stream;
}

}  // namespace mmc::coil
