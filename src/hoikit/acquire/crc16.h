// The checksum of every line of the device protocol (docs/protocol.md "Link and
// framing"): CRC-16/CCITT-FALSE, polynomial 0x1021, initial value 0xFFFF, no
// reflection, no final XOR. The CRC of "123456789" is 0x29B1.
#pragma once

#include <cstdint>
#include <string_view>

namespace hoikit {

// Bitwise (8 shifts per byte): a line is at most 200 bytes, so a table would save
// well under a microsecond per line, against a serial line's ~17 ms at 115200 baud.
std::uint16_t Crc16CcittFalse(std::string_view bytes);

}  // namespace hoikit
