#pragma once
// Datagrams an attacker or a broken publisher could put on a channel, made from one valid
// encoding of the channel's type: noise, truncations, junk after the message, a wrong type
// fingerprint, and every field position overwritten with lengths that are negative, zero or
// huge and with doubles that are NaN, infinite or enormous. The same seed gives the same set.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mmc::testing {

using Datagram = std::vector<std::uint8_t>;

struct HostileOptions {
  std::uint64_t seed = 1;
  /// Field overwrites reach this far into the message (bytes): a header, not a frame's pixels.
  std::size_t max_offset = 160;
};

std::vector<Datagram> hostile_datagrams(const Datagram& valid, const HostileOptions& options = {});

/// The LCM encoding of `message` (fingerprint first).
template <class Message>
Datagram encoded(const Message& message) {
  Datagram bytes(static_cast<std::size_t>(message.getEncodedSize()));
  message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace mmc::testing
