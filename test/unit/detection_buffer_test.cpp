#include "rfid_stereo_nav/core/rfid/detection_buffer.h"

#include <gtest/gtest.h>

using rfid_stereo_nav::core::DetectionBuffer;

TEST(DetectionBuffer, NineOfTenIsPointNine)
{
  DetectionBuffer b(10);
  for (int i = 0; i < 9; ++i) b.push(true);
  b.push(false);
  EXPECT_TRUE(b.full());
  EXPECT_DOUBLE_EQ(b.fraction(), 0.9);
}

TEST(DetectionBuffer, OldestResultsFallOut)
{
  DetectionBuffer b(4);
  for (int i = 0; i < 4; ++i) b.push(true);
  b.push(false);
  b.push(false);
  EXPECT_DOUBLE_EQ(b.fraction(), 0.5);
  b.push(false);
  b.push(false);
  EXPECT_DOUBLE_EQ(b.fraction(), 0.0);
  EXPECT_FALSE(b.anySeen());
}

TEST(DetectionBuffer, PartialBufferCountsOnlyWhatItHolds)
{
  DetectionBuffer b(10);
  EXPECT_DOUBLE_EQ(b.fraction(), 0.0);
  b.push(true);
  b.push(false);
  b.push(true);
  EXPECT_EQ(b.size(), 3u);
  EXPECT_NEAR(b.fraction(), 2.0 / 3.0, 1e-12);
  b.clear();
  EXPECT_EQ(b.size(), 0u);
}

TEST(DetectionBuffer, ZeroCapacityIsRefused)
{
  EXPECT_THROW(DetectionBuffer(0), std::invalid_argument);
}
