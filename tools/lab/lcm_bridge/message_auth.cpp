#include "tools/lab/lcm_bridge/message_auth.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace mmc::lcm_bridge {
namespace {

void require_sodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium cannot be initialised");
}

}  // namespace

std::int64_t wall_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

AuthKey AuthKey::generate() {
  require_sodium();
  AuthKey key;
  randombytes_buf(key.bytes_.data(), key.bytes_.size());
  return key;
}

AuthKey AuthKey::read(const std::filesystem::path& path) {
  require_sodium();
  struct stat info {};
  if (stat(path.c_str(), &info) != 0) {
    throw UserError(path.string() + ": cannot read the key file: " + std::strerror(errno));
  }
  if ((info.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    throw UserError(path.string() + ": the key file may be read or written by others than its owner (chmod 600 it)");
  }
  std::ifstream in(path);
  std::string hex;
  in >> hex;
  AuthKey key;
  std::size_t length = 0;
  if (hex.size() != 2 * kBytes ||
      sodium_hex2bin(key.bytes_.data(), key.bytes_.size(), hex.data(), hex.size(), nullptr, &length, nullptr) != 0 ||
      length != kBytes) {
    throw UserError(path.string() + ": a key file holds 64 hex digits (32 bytes)");
  }
  return key;
}

void AuthKey::write(const std::filesystem::path& path) const {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw UserError(path.string() + ": cannot create the key file: " + std::strerror(errno));
  std::string hex(2 * kBytes + 1, '\0');
  sodium_bin2hex(hex.data(), hex.size(), bytes_.data(), bytes_.size());
  hex.back() = '\n';
  const bool written = ::write(fd, hex.data(), hex.size()) == static_cast<ssize_t>(hex.size());
  ::close(fd);
  if (!written) throw UserError(path.string() + ": cannot write the key file");
}

std::array<std::uint8_t, 32> AuthKey::mac(const std::vector<std::uint8_t>& data) const {
  static_assert(crypto_auth_hmacsha256_BYTES == 32 && crypto_auth_hmacsha256_KEYBYTES == kBytes);
  std::array<std::uint8_t, 32> out{};
  crypto_auth_hmacsha256(out.data(), data.data(), data.size(), bytes_.data());
  return out;
}

bool ReplayWindow::accept(std::int64_t seq) {
  constexpr std::uint64_t kW = kWidth;
  // Differences in unsigned arithmetic: seq comes from the bus and may be anything.
  if (!highest_ || seq > *highest_) {
    const std::uint64_t shift = highest_ ? static_cast<std::uint64_t>(seq) - static_cast<std::uint64_t>(*highest_) : kW;
    seen_ = shift >= kW ? 0 : seen_ << shift;
    seen_ |= 1;
    highest_ = seq;
    return true;
  }
  const std::uint64_t age = static_cast<std::uint64_t>(*highest_) - static_cast<std::uint64_t>(seq);
  if (age >= kW) return false;
  const std::uint64_t bit = std::uint64_t{1} << age;
  if (seen_ & bit) return false;
  seen_ |= bit;
  return true;
}

std::optional<std::string> MessageVerifier::check(const std::array<std::uint8_t, 32>& expected,
                                                  const std::array<std::uint8_t, 32>& got, std::int64_t seq,
                                                  std::int64_t utime, std::int64_t now_utime) {
  if (sodium_memcmp(expected.data(), got.data(), expected.size()) != 0) {
    return "not authenticated (no MAC, or one made without the lab's key)";
  }
  const double age_s = (static_cast<double>(now_utime) - static_cast<double>(utime)) * 1e-6;  // no overflow
  if (!(std::abs(age_s) <= max_age_s_)) {
    std::ostringstream why;
    why << "authenticated but stale: stamped " << age_s << " s from this clock (at most " << max_age_s_ << " s)";
    return why.str();
  }
  if (!window_.accept(seq)) return "authenticated but replayed: seq " + std::to_string(seq) + " was used or is too old";
  return std::nullopt;
}

}  // namespace mmc::lcm_bridge
