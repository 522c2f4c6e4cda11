#pragma once
// A non-blocking byte stream on a file descriptor (a serial port or a pseudo-terminal), owned
// with RAII. Reading and writing tell "nothing now" apart from "the other end is gone" (end of
// file, EIO or a hang-up), which is how a vanished device is noticed.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mmc::coil {

enum class StreamStatus { kOk, kGone };

class ByteStream {
 public:
  ByteStream() = default;
  /// Takes ownership of `fd` (already non-blocking); `name` appears in error texts.
  ByteStream(int fd, std::string name);
  ~ByteStream();
  ByteStream(ByteStream&& other) noexcept;
  ByteStream& operator=(ByteStream&& other) noexcept;
  ByteStream(const ByteStream&) = delete;
  ByteStream& operator=(const ByteStream&) = delete;

  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  const std::string& name() const { return name_; }

  /// Appends whatever can be read now to `out`.
  StreamStatus read_available(std::vector<std::uint8_t>& out);
  /// Writes `bytes`; what does not fit now is dropped (the protocol resynchronises on the next
  /// frame and set-points are repeated every step).
  StreamStatus write(std::span<const std::uint8_t> bytes);
  /// Waits up to `timeout_ms` for something to read (or a hang-up).
  void wait_readable(int timeout_ms) const;
  /// Why the last call returned kGone.
  const std::string& error() const { return error_; }
  void close();

 private:
  int fd_ = -1;
  std::string name_;
  std::string error_;
};

}  // namespace mmc::coil
