// CRC-16/CCITT-FALSE, the checksum of every line of the device protocol
// (docs/protocol.md "Link and framing"): polynomial 0x1021, initial value 0xFFFF, no
// reflection, no final XOR. The CRC of the nine bytes "123456789" is 0x29B1.
//
// Bitwise, without a table: a 200-byte line costs 1600 shift steps, a few
// microseconds on an ESP32, and no 512 bytes of flash.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hoikit::firmware {

inline constexpr std::uint16_t kCrc16Init = 0xFFFF;

// Continues a CRC over `size` more bytes (start from kCrc16Init).
std::uint16_t Crc16Update(std::uint16_t crc, const char* data, std::size_t size);

// The CRC of `size` bytes.
inline std::uint16_t Crc16(const char* data, std::size_t size) {
  return Crc16Update(kCrc16Init, data, size);
}

}  // namespace hoikit::firmware
