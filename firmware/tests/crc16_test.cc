// CRC-16/CCITT-FALSE against known values: the catalogue's check value for
// "123456789" and values from Python's binascii.crc_hqx(data, 0xFFFF), an
// independent implementation of the same CRC.
#include "hoikit_fw/crc16.h"

#include <gtest/gtest.h>

#include <string>

namespace hoikit::firmware {
namespace {

std::uint16_t CrcOf(const std::string& s) { return Crc16(s.data(), s.size()); }

TEST(Crc16, CatalogueCheckValue) { EXPECT_EQ(CrcOf("123456789"), 0x29B1); }

TEST(Crc16, KnownValues) {
  EXPECT_EQ(CrcOf(""), 0xFFFF);  // the initial value, no final XOR
  EXPECT_EQ(CrcOf("A"), 0xB915);
  EXPECT_EQ(CrcOf("1 HELLO 1"), 0xB18E);
  EXPECT_EQ(CrcOf("1 OK hoikit-box 1 0.3.0 ESP32-7C9EBD0A1B2C"), 0xBA2E);
  EXPECT_EQ(CrcOf("0 EVT DONE 160 11161"), 0x204E);
  std::string all_bytes;
  for (int i = 0; i < 256; ++i) all_bytes.push_back(static_cast<char>(i));
  EXPECT_EQ(CrcOf(all_bytes), 0x3FBD);  // bytes >= 0x80 are not sign-extended
}

TEST(Crc16, UpdateContinuesTheSameCrc) {
  const std::string text = "4 ROT 160 300 1500";
  for (std::size_t split = 0; split <= text.size(); ++split) {
    const std::uint16_t head = Crc16Update(kCrc16Init, text.data(), split);
    EXPECT_EQ(Crc16Update(head, text.data() + split, text.size() - split), CrcOf(text));
  }
}

TEST(Crc16, DetectsEverySingleByteChange) {
  const std::string text = "12 OK 160 733";
  const std::uint16_t crc = CrcOf(text);
  for (std::size_t i = 0; i < text.size(); ++i) {
    for (int value = 0; value < 256; ++value) {
      if (static_cast<char>(value) == text[i]) continue;
      std::string changed = text;
      changed[i] = static_cast<char>(value);
      ASSERT_NE(CrcOf(changed), crc) << "byte " << i << " = " << value;
    }
  }
}

}  // namespace
}  // namespace hoikit::firmware
