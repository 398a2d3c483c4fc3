// The simulated reader's view of a world: landmarks read near them and never far away, the
// walking person's tag moving with the person, antennas that are not mounted.
#include "rfid_stereo_nav/core/sim/rfid_scene.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace rfid_stereo_nav::core;

namespace
{

const World& corridor()
{
  static const World w = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  return w;
}

std::vector<AntennaMount> twoAntennas()
{
  return {AntennaMount{0, mrpt::math::TPose2D(0.25, 0.10, M_PI / 4)},
          AntennaMount{1, mrpt::math::TPose2D(0.25, -0.10, -M_PI / 4)}};
}

/// Fraction of @p cycles in which @p antenna reads @p tag with the robot at @p robot.
double readRate(RfidScene& scene, int antenna, const std::string& tag,
                const mrpt::math::TPose2D& robot, double time_s, int cycles = 200)
{
  int reads = 0;
  for (int i = 0; i < cycles; ++i) {
    // Antenna 0, the first mounted, starts each cycle.
    auto seen = scene.sight(0, robot, time_s);
    if (antenna != 0) seen = scene.sight(antenna, robot, time_s);
    reads += std::any_of(seen.begin(), seen.end(),
                         [&](const RfidSighting& s) { return s.tag_id == tag; });
  }
  return static_cast<double>(reads) / cycles;
}

}  // namespace

TEST(RfidScene, ReadsALandmarkBesideTheRobotAndNeverOneFarAway)
{
  RfidScene scene(corridor(), RfidSceneParams{}, twoAntennas(), 3);
  // Tag 10000102 is on the left wall at (1.585, 1.165). The left antenna, at (0.25, 0.10) in
  // base_link and looking 45 deg left, has it on its boresight 1.5 m away with the robot here.
  const mrpt::math::TPose2D beside(1.585 - 1.065 - 0.25, 0.0, 0.0);
  EXPECT_GT(readRate(scene, 0, "10000102", beside, 0.0), 0.3);
  // Node F's tags are 13 m away: beyond even the spurious reads' range.
  EXPECT_EQ(readRate(scene, 0, "10000601", beside, 0.0), 0.0);
  EXPECT_EQ(readRate(scene, 1, "10000601", beside, 0.0), 0.0);
}

TEST(RfidScene, SignalStrengthFallsWithDistance)
{
  RfidSceneParams p;
  p.rssi_sigma_db = 0.0;
  p.truth.sensitivity_sigma = 0.0;
  RfidScene scene(corridor(), p, twoAntennas(), 5);
  auto rssiOf = [&](const mrpt::math::TPose2D& robot) {
    for (int i = 0; i < 500; ++i) {
      for (const RfidSighting& s : scene.sight(0, robot, 0.0)) {
        if (s.tag_id == "10000102") return s.rssi_dbm;
      }
    }
    return 0.0;
  };
  const double near = rssiOf(mrpt::math::TPose2D(1.3, 0.6, M_PI / 4));
  const double far = rssiOf(mrpt::math::TPose2D(0.0, 0.0, M_PI / 4));
  ASSERT_LT(near, 0.0);
  ASSERT_LT(far, 0.0);
  EXPECT_GT(near, far + 5.0);
}

TEST(RfidScene, AWalkingPersonsTagMovesWithThePerson)
{
  const World& w = corridor();
  const WorldPerson& visitor = w.people.front();
  RfidScene scene(w, RfidSceneParams{}, twoAntennas(), 7);
  // The robot faces -x with the visitor's starting point on the boresight of its antenna 0
  // (at (0.25, 0.10) in base_link, looking 45 deg left: along 225 deg in the map), 1 m away.
  const Point2 start = personPosition(visitor, 0.0);
  const double d = 1.0 / std::sqrt(2.0);
  const mrpt::math::TPose2D robot(start.x_m + d + 0.25, start.y_m + d + 0.10, M_PI);
  EXPECT_GT(readRate(scene, 0, visitor.tag_id, robot, 0.0), 0.3);
  // Once the visitor has walked 6 m away along the path, no antenna reads the tag any more.
  const double later_s = 6.0 / visitor.speed_mps;
  ASSERT_GT(std::hypot(personPosition(visitor, later_s).x_m - robot.x,
                       personPosition(visitor, later_s).y_m - robot.y),
            6.0);
  EXPECT_EQ(readRate(scene, 0, visitor.tag_id, robot, later_s) +
                readRate(scene, 1, visitor.tag_id, robot, later_s),
            0.0);
}

TEST(RfidScene, AnAntennaThatIsNotMountedReadsNothing)
{
  RfidScene scene(corridor(), RfidSceneParams{}, twoAntennas(), 1);
  for (int i = 0; i < 50; ++i) EXPECT_TRUE(scene.sight(7, mrpt::math::TPose2D(1, 0, 0), 0).empty());
}

TEST(RfidScene, RejectsMissingOrDuplicateMounts)
{
  EXPECT_THROW(RfidScene(corridor(), RfidSceneParams{}, {}, 1), ConfigError);
  auto mounts = twoAntennas();
  mounts[1].antenna = 0;
  EXPECT_THROW(RfidScene(corridor(), RfidSceneParams{}, mounts, 1), ConfigError);
}
