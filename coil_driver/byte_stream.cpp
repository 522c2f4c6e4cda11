#include "coil_driver/byte_stream.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace mmc::coil {

ByteStream::ByteStream(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}

ByteStream::~ByteStream() { close(); }

ByteStream::ByteStream(ByteStream&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), name_(std::move(other.name_)), error_(std::move(other.error_)) {}

ByteStream& ByteStream::operator=(ByteStream&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
    name_ = std::move(other.name_);
    error_ = std::move(other.error_);
  }
  return *this;
}

void ByteStream::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

StreamStatus ByteStream::read_available(std::vector<std::uint8_t>& out) {
  std::uint8_t buffer[512];
  for (;;) {
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n > 0) {
      out.insert(out.end(), buffer, buffer + n);
      continue;
    }
    if (n == 0) {
      error_ = name_ + ": end of file (device closed)";
      return StreamStatus::kGone;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return StreamStatus::kOk;
    error_ = name_ + ": read: " + std::strerror(errno);
    return StreamStatus::kGone;
  }
}

StreamStatus ByteStream::write(std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n > 0) {
      bytes = bytes.subspan(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return StreamStatus::kOk;
    error_ = name_ + ": write: " + (n < 0 ? std::strerror(errno) : "nothing written");
    return StreamStatus::kGone;
  }
  return StreamStatus::kOk;
}

void ByteStream::wait_readable(int timeout_ms) const {
  pollfd p{fd_, POLLIN, 0};
  ::poll(&p, 1, timeout_ms);
}

}  // namespace mmc::coil
