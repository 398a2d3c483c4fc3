#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/common/crc16.h"

#include <algorithm>

#include <gtest/gtest.h>

using namespace rfid_stereo_nav::core;

namespace
{

TagDescription chair()
{
  TagDescription d;
  d.kind = TagKind::kObstacle;
  d.object_class = ObjectClass::kChair;
  d.hue_min = 5;
  d.hue_max = 20;
  d.sat_min = 100;
  d.val_min = 50;
  d.footprint_length_m = 0.45;
  d.footprint_width_m = 0.5;
  d.radius_m = 0.336;
  d.height_m = 0.9;
  d.world_x_m = -12.345;
  d.world_y_m = 7.0;
  d.node_id = 3;
  d.node_index = 2;
  d.label = "red chair";
  return d;
}

std::vector<std::uint8_t> bytesOf(const TagDescription& d)
{
  const auto a = encodeTagMemory(d);
  return {a.begin(), a.end()};
}

}  // namespace

TEST(TagMemory, RoundTripKeepsEveryFieldToTheMillimetre)
{
  TagDescription out;
  ASSERT_EQ(decodeTagMemory(bytesOf(chair()), out), TagMemoryStatus::kOk);
  EXPECT_EQ(out.kind, TagKind::kObstacle);
  EXPECT_EQ(out.object_class, ObjectClass::kChair);
  EXPECT_EQ(out.hue_max, 20);
  EXPECT_NEAR(out.radius_m, 0.336, 1e-9);
  EXPECT_NEAR(out.world_x_m, -12.345, 1e-9);
  EXPECT_EQ(out.node_index, 2);
  EXPECT_EQ(out.label, "red chair");
}

TEST(TagMemory, HalfTheNarrowerSideIsHowNearAWallTheCentreCanStand)
{
  TagDescription d = chair();  // 0.45 x 0.5 m
  EXPECT_DOUBLE_EQ(d.halfNarrowerSideM(), 0.225);
  d.footprint_length_m = 1.2;
  d.footprint_width_m = 0.6;
  EXPECT_DOUBLE_EQ(d.halfNarrowerSideM(), 0.3) << "a table, whichever side is the length";
  EXPECT_DOUBLE_EQ(TagDescription{}.halfNarrowerSideM(), 0.0) << "no footprint";
}

TEST(TagMemory, LayoutIsLittleEndianAtTheDocumentedOffsets)
{
  const std::vector<std::uint8_t> b = bytesOf(chair());
  EXPECT_EQ(b[0], kTagMemoryMagic);
  EXPECT_EQ(b[1], 1);
  // radius 336 mm = 0x0150 at offset 12.
  EXPECT_EQ(b[12], 0x50);
  EXPECT_EQ(b[13], 0x01);
  // world_x -12345 mm = 0xFFFFCFC7 at offset 16.
  EXPECT_EQ(b[16], 0xC7);
  EXPECT_EQ(b[19], 0xFF);
}

TEST(TagMemory, EveryCorruptedByteIsCaught)
{
  const std::vector<std::uint8_t> good = bytesOf(chair());
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::vector<std::uint8_t> bad = good;
    bad[i] ^= 0x10;
    TagDescription out;
    EXPECT_NE(decodeTagMemory(bad, out), TagMemoryStatus::kOk) << "byte " << i;
  }
}

TEST(TagMemory, ChecksumFailureLeavesTheDescriptionAlone)
{
  std::vector<std::uint8_t> bad = bytesOf(chair());
  bad[40] ^= 0xFF;
  TagDescription out;
  out.label = "untouched";
  EXPECT_EQ(decodeTagMemory(bad, out), TagMemoryStatus::kBadChecksum);
  EXPECT_EQ(out.label, "untouched");
}

TEST(TagMemory, BlankWrongSizeAndForeignMemory)
{
  TagDescription out;
  EXPECT_EQ(decodeTagMemory(std::vector<std::uint8_t>(72, 0x00), out), TagMemoryStatus::kBlank);
  EXPECT_EQ(decodeTagMemory(std::vector<std::uint8_t>(72, 0xFF), out), TagMemoryStatus::kBlank);
  EXPECT_EQ(decodeTagMemory(std::vector<std::uint8_t>(71, 0x01), out), TagMemoryStatus::kWrongSize);
  std::vector<std::uint8_t> foreign(72, 0x01);
  EXPECT_EQ(decodeTagMemory(foreign, out), TagMemoryStatus::kBadMagic);
}

TEST(TagMemory, ValuesThatDoNotFitAreRejected)
{
  TagDescription d = chair();
  d.label = std::string(38, 'x');
  EXPECT_THROW(encodeTagMemory(d), std::invalid_argument);
  d = chair();
  d.radius_m = -0.1;
  EXPECT_THROW(encodeTagMemory(d), std::invalid_argument);
  d = chair();
  d.hue_max = 200;
  EXPECT_THROW(encodeTagMemory(d), std::invalid_argument);
}

TEST(TagMemory, OnlyTheCanonicalEncodingDecodes)
{
  // Memory that decodes must encode back to the same bytes (found by fuzz/tag_memory_fuzz).
  const auto resealed = [](std::vector<std::uint8_t> b) {
    const std::uint16_t crc = rfid_stereo_nav::core::crc16Xmodem(b.data(), 70);
    b[70] = static_cast<std::uint8_t>(crc & 0xFF);
    b[71] = static_cast<std::uint8_t>(crc >> 8);
    return b;
  };
  const std::vector<std::uint8_t> good = bytesOf(chair());
  TagDescription out;
  std::vector<std::uint8_t> b = good;
  b[30] = 0x4C;  // marker field 588 = id 587, one beyond AprilTag 36h11
  b[31] = 0x02;
  EXPECT_EQ(decodeTagMemory(resealed(b), out), TagMemoryStatus::kBadField);
  b = good;
  b[69] = 'x';  // after the label's NUL
  EXPECT_EQ(decodeTagMemory(resealed(b), out), TagMemoryStatus::kBadField);
  b = good;
  std::fill(b.begin() + 32, b.begin() + 70, 'a');  // 38 characters, no NUL
  EXPECT_EQ(decodeTagMemory(resealed(b), out), TagMemoryStatus::kBadField);
  b = good;
  b[16] = b[17] = b[18] = 0x00;
  b[19] = 0x80;  // world x = INT32_MIN, which encode refuses
  EXPECT_EQ(decodeTagMemory(resealed(b), out), TagMemoryStatus::kBadField);
  EXPECT_EQ(decodeTagMemory(resealed(good), out), TagMemoryStatus::kOk);
}

TEST(TagMemory, MarkerIdIsStoredPlusOneAtOffset30)
{
  TagDescription d = chair();
  EXPECT_EQ(d.marker_id, -1);
  std::vector<std::uint8_t> b = bytesOf(d);
  EXPECT_EQ(b[30], 0);
  EXPECT_EQ(b[31], 0);
  TagDescription out;
  ASSERT_EQ(decodeTagMemory(b, out), TagMemoryStatus::kOk);
  EXPECT_EQ(out.marker_id, -1);

  for (const int id : {0, 1, 255, 256, 586}) {
    d.marker_id = id;
    b = bytesOf(d);
    EXPECT_EQ(b[30] | (b[31] << 8), id + 1) << "id " << id;
    ASSERT_EQ(decodeTagMemory(b, out), TagMemoryStatus::kOk) << "id " << id;
    EXPECT_EQ(out.marker_id, id);
    const auto again = encodeTagMemory(out);
    EXPECT_TRUE(std::equal(again.begin(), again.end(), b.begin())) << "id " << id;
  }
}

TEST(TagMemory, MarkerIdOutsideTheDictionaryIsRejected)
{
  TagDescription d = chair();
  d.marker_id = 587;
  EXPECT_THROW(encodeTagMemory(d), std::invalid_argument);
  d.marker_id = -2;
  EXPECT_THROW(encodeTagMemory(d), std::invalid_argument);

  d.marker_id = 586;
  std::vector<std::uint8_t> b = bytesOf(d);
  b[30] = 0xFF;  // 0x02FF = 767
  const std::uint16_t crc = rfid_stereo_nav::core::crc16Xmodem(b.data(), 70);
  b[70] = static_cast<std::uint8_t>(crc & 0xFF);
  b[71] = static_cast<std::uint8_t>(crc >> 8);
  TagDescription out;
  out.label = "untouched";
  EXPECT_EQ(decodeTagMemory(b, out), TagMemoryStatus::kBadField);
  EXPECT_EQ(out.label, "untouched");
}
