#include "coil_driver/pseudo_terminal.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/error.hpp"

namespace mmc::coil {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw UserError("pseudo-terminal: " + what + ": " + std::strerror(errno));
}

}  // namespace

PseudoTerminal::PseudoTerminal(std::filesystem::path link) : link_(std::move(link)) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master < 0) fail("posix_openpt");
  master_ = ByteStream(master, "pty master");
  if (grantpt(master) != 0 || unlockpt(master) != 0) fail("grantpt/unlockpt");
  char name[128];
  if (ptsname_r(master, name, sizeof name) != 0) fail("ptsname");
  slave_path_ = name;
  const int slave = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (slave < 0) fail(std::string("open ") + name);
  slave_keepalive_ = ByteStream(slave, slave_path_);
  termios tio{};
  if (tcgetattr(slave, &tio) != 0) fail("tcgetattr");
  cfmakeraw(&tio);  // no echo, no line editing, no newline translation: bytes pass unchanged
  if (tcsetattr(slave, TCSANOW, &tio) != 0) fail("tcsetattr");
  if (link_.empty()) return;
  std::error_code ec;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(link_, ec))) {
    std::filesystem::remove(link_, ec);
  } else if (std::filesystem::exists(link_, ec)) {
    throw UserError(link_.string() + ": exists and is not a symbolic link; not replacing it");
  }
  std::filesystem::create_symlink(slave_path_, link_, ec);
  if (ec) throw UserError(link_.string() + ": cannot create the link: " + ec.message());
}

PseudoTerminal::~PseudoTerminal() {
  if (!link_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(link_, ignored);
  }
}

std::string PseudoTerminal::device_path() const { return link_.empty() ? slave_path_ : link_.string(); }

}  // namespace mmc::coil
