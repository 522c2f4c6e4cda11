#pragma once
// CRC-16/CCITT-FALSE (polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR):
// the check value of "123456789" is 0x29B1. Detects every error of up to three bits and every
// burst up to 16 bits in the short frames of the firmware protocol.

#include <cstdint>
#include <span>

namespace mmc::coil {

std::uint16_t crc16_ccitt(std::span<const std::uint8_t> data);

}  // namespace mmc::coil
