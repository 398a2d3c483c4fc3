#include "rfid_stereo_nav/core/common/crc16.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using rfid_stereo_nav::core::crc16Xmodem;

TEST(Crc16, CheckValueOfTheXmodemVariant)
{
  const std::string s = "123456789";
  EXPECT_EQ(crc16Xmodem(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()), 0x31C3);
}

TEST(Crc16, EmptyInputKeepsTheStartValue)
{
  EXPECT_EQ(crc16Xmodem(nullptr, 0), 0x0000);
  EXPECT_EQ(crc16Xmodem(nullptr, 0, 0x1234), 0x1234);
}

TEST(Crc16, CanBeContinuedAcrossChunks)
{
  const std::vector<std::uint8_t> all{0x21, 0x00, 0x03, 0xE8};
  const std::uint16_t whole = crc16Xmodem(all.data(), all.size());
  const std::uint16_t first = crc16Xmodem(all.data(), 2);
  EXPECT_EQ(crc16Xmodem(all.data() + 2, 2, first), whole);
}

TEST(Crc16, MaxonDesVectorSetVelocity)
{
  // docs/des_protocol.md, test vectors: SetVelocity(+1000) = 21 | 00 E8 03 8F 68; the CRC runs over
  // OpCode, LenM1, then each word high byte first.
  const std::vector<std::uint8_t> over{0x21, 0x00, 0x03, 0xE8};
  EXPECT_EQ(crc16Xmodem(over.data(), over.size()), 0x688F);
}
