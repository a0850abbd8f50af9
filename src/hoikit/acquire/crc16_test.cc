#include "hoikit/acquire/crc16.h"

#include <gtest/gtest.h>

namespace hoikit {
namespace {

TEST(Crc16CcittFalse, CheckValueOfTheStandard) {
  // The catalogue's check value of CRC-16/CCITT-FALSE (docs/protocol.md).
  EXPECT_EQ(Crc16CcittFalse("123456789"), 0x29B1);
}

TEST(Crc16CcittFalse, EmptyInputIsTheInitialValue) {
  EXPECT_EQ(Crc16CcittFalse(""), 0xFFFF);
}

TEST(Crc16CcittFalse, DetectsEverySingleBitFlip) {
  const std::string body = "4 ROT 160 300 1500";
  const std::uint16_t crc = Crc16CcittFalse(body);
  for (std::size_t i = 0; i < body.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string flipped = body;
      flipped[i] = static_cast<char>(flipped[i] ^ (1 << bit));
      EXPECT_NE(Crc16CcittFalse(flipped), crc) << "byte " << i << " bit " << bit;
    }
  }
}

}  // namespace
}  // namespace hoikit
