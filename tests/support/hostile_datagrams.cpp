#include "tests/support/hostile_datagrams.hpp"

#include <bit>
#include <cstring>
#include <limits>
#include <random>

namespace mmc::testing {
namespace {

// LCM encodes big-endian.
void put_big_endian(Datagram& bytes, std::size_t offset, std::uint64_t value, int width) {
  for (int k = 0; k < width; ++k) {
    bytes[offset + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(value >> (8 * (width - 1 - k)));
  }
}

Datagram noise(std::mt19937_64& random, std::size_t size) {
  Datagram bytes(size);
  for (std::uint8_t& b : bytes) b = static_cast<std::uint8_t>(random());
  return bytes;
}

}  // namespace

std::vector<Datagram> hostile_datagrams(const Datagram& valid, const HostileOptions& options) {
  std::mt19937_64 random(options.seed);
  std::vector<Datagram> out;
  for (std::size_t size : {0, 1, 4, 7, 8, 9, 64, 1000}) out.push_back(noise(random, size));

  for (std::size_t size : {std::size_t{1}, std::size_t{8}, valid.size() / 4, valid.size() / 2, valid.size() - 1}) {
    if (size < valid.size()) out.emplace_back(valid.begin(), valid.begin() + static_cast<std::ptrdiff_t>(size));
  }
  for (std::size_t extra : {1, 16}) {
    Datagram longer = valid;
    const Datagram junk = noise(random, extra);
    longer.insert(longer.end(), junk.begin(), junk.end());
    out.push_back(std::move(longer));
  }
  for (std::size_t k = 0; k < 8 && k < valid.size(); ++k) {
    Datagram wrong = valid;
    wrong[k] ^= 0x5a;
    out.push_back(std::move(wrong));
  }

  // Lengths and counts are int32, values int64 or double; fields are packed, so every offset.
  const std::size_t end = std::min(valid.size(), options.max_offset);
  constexpr std::uint32_t kLengths[] = {0xffffffffu, 0x80000000u, 0x7fffffffu, 0u, 65000u};
  const std::uint64_t doubles[] = {std::bit_cast<std::uint64_t>(std::numeric_limits<double>::quiet_NaN()),
                                   std::bit_cast<std::uint64_t>(std::numeric_limits<double>::infinity()),
                                   std::bit_cast<std::uint64_t>(-std::numeric_limits<double>::infinity()),
                                   std::bit_cast<std::uint64_t>(1e308)};
  for (std::size_t offset = 8; offset + 4 <= end; ++offset) {
    for (std::uint32_t length : kLengths) {
      Datagram mutated = valid;
      put_big_endian(mutated, offset, length, 4);
      out.push_back(std::move(mutated));
    }
  }
  for (std::size_t offset = 8; offset + 8 <= end; ++offset) {
    for (std::uint64_t value : doubles) {
      Datagram mutated = valid;
      put_big_endian(mutated, offset, value, 8);
      out.push_back(std::move(mutated));
    }
  }
  return out;
}

}  // namespace mmc::testing
