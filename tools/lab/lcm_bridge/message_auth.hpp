#pragma once
// Authenticated safety channels (docs/security.md). LCM has no security: any process that can
// reach the multicast group can publish. The messages that move or re-arm the coils and that
// choose what the lab does — field commands (MMC_FIELD_CMD), coil resets (MMC_COIL_RESET) and
// goals (MMC_GOAL) — carry an HMAC-SHA256 (libsodium) of their encoding under the lab's secret
// key. A receiver holding the key applies a message only when its MAC verifies, its utime is
// within a few seconds of the receiver's clock, and its seq was not accepted before (a replay
// window per channel, as IPsec's); everything else is refused and counted, never applied.
//
//   const AuthKey key = AuthKey::read(lab.auth_key_file);        // or AuthKey::generate()
//   sign(command, key);                      lcm.publish("MMC_FIELD_CMD", &command);
//   MessageVerifier verifier(key);           if (auto why = verifier.refusal(m, now)) reject(*why);

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mmc::lcm_bridge {

/// A lab's secret: 32 random bytes, kept in a file of 64 hex digits only its owner may read.
class AuthKey {
 public:
  static constexpr std::size_t kBytes = 32;

  /// A fresh key from the operating system's random source.
  static AuthKey generate();
  /// Reads a key file. Throws UserError naming the file when it is missing, does not hold 64
  /// hex digits, or can be read or written by its group or others.
  static AuthKey read(const std::filesystem::path& path);
  /// Writes the key to a new file created with mode 0600; throws UserError if it exists.
  void write(const std::filesystem::path& path) const;

  /// HMAC-SHA256 of `data` under this key.
  std::array<std::uint8_t, 32> mac(const std::vector<std::uint8_t>& data) const;

 private:
  AuthKey() = default;
  std::array<std::uint8_t, kBytes> bytes_{};
};

/// Which sequence numbers of one sender were accepted: the highest, and a 64-wide window below
/// it, so a datagram reordered by the network is still taken once and a copy never again.
class ReplayWindow {
 public:
  /// True, and remembered, when `seq` was not accepted before and is not older than the window.
  bool accept(std::int64_t seq);

 private:
  static constexpr std::int64_t kWidth = 64;
  std::optional<std::int64_t> highest_;
  std::uint64_t seen_ = 0;  // bit k: highest_ − k was accepted
};

/// Microseconds since the epoch, the clock message utimes are stamped with.
std::int64_t wall_utime();

/// The MAC input of a message: its encoding with the mac field zeroed.
template <class Message>
std::vector<std::uint8_t> mac_input(Message message) {
  std::fill(std::begin(message.mac), std::end(message.mac), std::uint8_t{0});
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

/// Sets `message.mac` under `key`; sign after every other field is set.
template <class Message>
void sign(Message& message, const AuthKey& key) {
  const std::array<std::uint8_t, 32> mac = key.mac(mac_input(message));
  std::copy(mac.begin(), mac.end(), std::begin(message.mac));
}

/// The receiving end of one authenticated channel.
class MessageVerifier {
 public:
  /// Messages whose utime differs from the receiver's clock by more than `max_age_s` are refused.
  explicit MessageVerifier(AuthKey key, double max_age_s = 5.0) : key_(std::move(key)), max_age_s_(max_age_s) {}

  /// Why `message` must not be applied, or nullopt (and its seq is then used up).
  template <class Message>
  std::optional<std::string> refusal(const Message& message, std::int64_t now_utime) {
    const std::array<std::uint8_t, 32> expected = key_.mac(mac_input(message));
    std::array<std::uint8_t, 32> got;
    std::copy(std::begin(message.mac), std::end(message.mac), got.begin());
    return check(expected, got, message.seq, message.utime, now_utime);
  }

 private:
  std::optional<std::string> check(const std::array<std::uint8_t, 32>& expected, const std::array<std::uint8_t, 32>& got,
                                   std::int64_t seq, std::int64_t utime, std::int64_t now_utime);
  AuthKey key_;
  double max_age_s_;
  ReplayWindow window_;
};

/// `handler` for the messages `verifier` accepts, or for all without a verifier. A refused
/// message throws, so that its Subscription counts and logs it (subscription.hpp).
template <class Message, class Handler>
auto authenticated(std::optional<MessageVerifier>& verifier, Handler handler) {
  return [&verifier, handler = std::move(handler)](const Message& message) {
    if (verifier) {
      if (const std::optional<std::string> why = verifier->refusal(message, wall_utime())) throw std::runtime_error(*why);
    }
    handler(message);
  };
}

}  // namespace mmc::lcm_bridge
