#include "rfid_stereo_nav/core/rfid/cycle_csv.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace rfid_stereo_nav::core;

TEST(CycleCsv, RowsWithTheSameStampFormOneCycle)
{
  std::istringstream in(
      "t,x,y,yaw,tag_id,seen\n"
      "0.1,1.0,2.0,0.5,a,1\n"
      "0.1,1.0,2.0,0.5,b,0\n"
      "0.2,1.1,2.0,0.5,a,0\n"
      "0.2,1.1,2.0,0.5,b,0\n"
      "\n"
      "0.3,1.2,2.0,0.5,b,1\n");
  const std::vector<InventoryCycle> c = readCyclesCsv(in, "x.csv");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c[0].stamp_s, 0.1);
  ASSERT_EQ(c[0].antennas.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].antennas[0].pose_in_map.phi, 0.5);
  ASSERT_EQ(c[0].reads.size(), 1u);
  EXPECT_EQ(c[0].reads[0].tag_id, "a");
  EXPECT_TRUE(c[1].reads.empty());
  ASSERT_EQ(c[2].reads.size(), 1u);
  EXPECT_EQ(c[2].reads[0].tag_id, "b");
}

TEST(CycleCsv, MalformedRowsNameTheLine)
{
  auto error = [](const std::string& text) {
    std::istringstream in(text);
    try {
      readCyclesCsv(in, "bad.csv");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("t,x,y\n").find("line 1"), std::string::npos);
  EXPECT_NE(error("t,x,y,yaw,tag_id,seen\n0.1,1,2,0,a\n").find("line 2"), std::string::npos);
  EXPECT_NE(error("t,x,y,yaw,tag_id,seen\n0.1,1,2,0,a,1\n0.2,x1,2,0,a,1\n").find("line 3"),
            std::string::npos);
  EXPECT_NE(error("t,x,y,yaw,tag_id,seen\n0.1,1,2,0,a,2\n").find("seen must be 0 or 1"),
            std::string::npos);
  EXPECT_NE(error("").find("bad.csv"), std::string::npos);
}

TEST(CycleCsv, NonFiniteNumbersAreKeptForTheTrackerToCount)
{
  std::istringstream in("t,x,y,yaw,tag_id,seen\n0.1,nan,2,0,a,1\n0.2,1,inf,0,a,1\n");
  const std::vector<InventoryCycle> c = readCyclesCsv(in, "x.csv");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_TRUE(std::isnan(c[0].antennas[0].pose_in_map.x));
  EXPECT_TRUE(std::isinf(c[1].antennas[0].pose_in_map.y));
}

TEST(CycleCsv, WriteThenReadRoundTrips)
{
  InventoryCycle a;
  a.stamp_s = 1.25;
  a.antennas.push_back(CycleAntenna{0, mrpt::math::TPose2D(0.5, -1.0, 0.25)});
  TagRead r;
  r.tag_id = "t2";
  a.reads.push_back(r);
  InventoryCycle b = a;
  b.stamp_s = 1.35;
  b.reads.clear();
  std::stringstream ss;
  writeCyclesCsv(ss, {a, b}, {"t1", "t2"});
  const std::vector<InventoryCycle> back = readCyclesCsv(ss, "mem");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_DOUBLE_EQ(back[0].antennas[0].pose_in_map.y, -1.0);
  ASSERT_EQ(back[0].reads.size(), 1u);
  EXPECT_EQ(back[0].reads[0].tag_id, "t2");
  EXPECT_TRUE(back[1].reads.empty());
}
