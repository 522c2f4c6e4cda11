#pragma once
// Consistent Overhead Byte Stuffing: re-codes a packet so that it holds no zero byte, at a cost
// of one byte per 254, so that a zero byte can delimit frames on a serial line. A receiver that
// starts mid-stream, or loses bytes, resynchronises at the next zero.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace mmc::coil {

/// The stuffed form of `data` (no zero byte in it, delimiters not included).
std::vector<std::uint8_t> cobs_encode(std::span<const std::uint8_t> data);

/// The original of a stuffed block, or nullopt when `stuffed` is not valid COBS (a zero byte,
/// or a code that runs past the end).
std::optional<std::vector<std::uint8_t>> cobs_decode(std::span<const std::uint8_t> stuffed);

}  // namespace mmc::coil
