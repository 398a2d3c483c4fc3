// The ros tier: grid and estimate messages, names, and antenna poses from TF (incl. missing).
#include "rfid_stereo_nav/core/planning/footprint_box.h"
#include "rfid_stereo_nav/core/rfid/simplified_sensor_model.h"
#include "rfid_stereo_nav/ros/avoidance_feeds.h"
#include "rfid_stereo_nav/ros/conversions.h"
#include "rfid_stereo_nav/ros/inventory_conversions.h"
#include "rfid_stereo_nav/ros/navigation_conversions.h"
#include "rfid_stereo_nav/ros/perception_conversions.h"

#include <cv_bridge/cv_bridge.h>
#include <gtest/gtest.h>
#include <tf2/LinearMath/Quaternion.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

using namespace rfid_stereo_nav;
using mrpt::math::TPose2D;

namespace
{

core::SensorModelPtr paperModel()
{
  return std::make_shared<core::SimplifiedSensorModel>(core::SimplifiedSensorModelParams{});
}

geometry_msgs::TransformStamped tf(const std::string& parent, const std::string& child, double x,
                                   double y, double yaw, double t)
{
  geometry_msgs::TransformStamped m;
  m.header.frame_id = parent;
  m.header.stamp = ros::Time(t);
  m.child_frame_id = child;
  m.transform.translation.x = x;
  m.transform.translation.y = y;
  tf2::Quaternion q;
  q.setRPY(0, 0, yaw);
  m.transform.rotation.x = q.x();
  m.transform.rotation.y = q.y();
  m.transform.rotation.z = q.z();
  m.transform.rotation.w = q.w();
  return m;
}

}  // namespace

TEST(RosConversions, OccupancyGridPeaksAtHundredWhereTheMassIs)
{
  core::PosteriorParams p;
  core::TagPosterior post(p, core::AntennaObservation{TPose2D(0, 0, 0), paperModel(), true});
  const nav_msgs::OccupancyGrid g = toOccupancyGrid(post, "map", ros::Time(5.0));
  EXPECT_EQ(g.header.frame_id, "map");
  EXPECT_EQ(g.info.width, post.grid().getSizeX());
  EXPECT_FLOAT_EQ(g.info.resolution, 0.04f);
  EXPECT_DOUBLE_EQ(g.info.origin.position.x, post.grid().getXMin());
  EXPECT_EQ(*std::max_element(g.data.begin(), g.data.end()), 100);
  // Inside the detection area 100, outside 0.5 / 0.9 of it: 56.
  const auto at = [&](double x, double y) {
    const int cx = static_cast<int>((x - g.info.origin.position.x) / g.info.resolution);
    const int cy = static_cast<int>((y - g.info.origin.position.y) / g.info.resolution);
    return g.data[static_cast<std::size_t>(cy) * g.info.width + static_cast<std::size_t>(cx)];
  };
  EXPECT_EQ(at(2.01, 0.01), 100);
  EXPECT_EQ(at(2.01, 1.5), 56);
}

TEST(RosConversions, EstimateMessageCarriesCovarianceAndState)
{
  core::TagEstimate e;
  e.tag_id = "chair_01";
  e.x_m = 1.5;
  e.y_m = -0.5;
  e.posterior.cov_xx_m2 = 0.01;
  e.posterior.cov_yy_m2 = 0.02;
  e.posterior.cov_xy_m2 = 0.003;
  e.posterior.cell_size_m = 0.04;
  e.posterior.credible_area_m2 = 0.05;
  e.state = core::TagState::kConverged;
  e.description.object_class = core::ObjectClass::kChair;
  const TagEstimate m = toMsg(e, "map", ros::Time(3.0));
  EXPECT_EQ(m.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(m.pose.pose.position.x, 1.5);
  EXPECT_NEAR(m.pose.covariance[0], 0.01 + 0.04 * 0.04 / 12.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.pose.covariance[1], 0.003);
  EXPECT_DOUBLE_EQ(m.pose.covariance[6], 0.003);
  EXPECT_DOUBLE_EQ(m.pose.covariance[35], 1e6);
  EXPECT_EQ(m.state, TagEstimate::STATE_CONVERGED);
  EXPECT_EQ(m.object_class, TagEstimate::CLASS_CHAIR);
  EXPECT_FLOAT_EQ(m.area90_m2, 0.05f);
}

TEST(RosConversions, MarkersOutlineTheCredibleRegion)
{
  core::PosteriorParams p;
  core::TagPosterior post(p, core::AntennaObservation{TPose2D(0, 0, 0), paperModel(), true});
  core::TagEstimate e;
  e.tag_id = "t";
  e.posterior = post.summarize();
  visualization_msgs::MarkerArray markers;
  appendTagMarkers(e, post, "map", ros::Time(1.0), 9, markers);
  ASSERT_EQ(markers.markers.size(), 3u);
  EXPECT_EQ(markers.markers[0].id, 9);
  const visualization_msgs::Marker& outline = markers.markers[1];
  EXPECT_EQ(outline.type, visualization_msgs::Marker::LINE_LIST);
  ASSERT_FALSE(outline.points.empty());
  EXPECT_EQ(outline.points.size() % 2, 0u);
  for (const geometry_msgs::Point& q : outline.points) {
    EXPECT_GE(q.x, post.grid().getXMin() - 1e-9);
    EXPECT_LE(q.x, post.grid().getXMax() + 1e-9);
  }
}

TEST(RosConversions, TagIdsBecomeValidTopicNames)
{
  EXPECT_EQ(rosNameForTag("chair_01"), "chair_01");
  EXPECT_EQ(rosNameForTag("E2003412"), "E2003412");
  EXPECT_EQ(rosNameForTag("0A1B"), "tag_0A1B");
  EXPECT_EQ(rosNameForTag("a-b c"), "a_b_c");
  EXPECT_EQ(rosNameForTag(""), "tag_");
}

TEST(InventoryConversions, AntennaPosesComeFromTfAndMissingOnesAreReported)
{
  core::TagLocalizerConfig config;
  config.antennas = {core::AntennaConfig{0, "ant_left", "", paperModel()},
                     core::AntennaConfig{1, "ant_right", "", paperModel()}};
  tf2::BufferCore buffer;
  buffer.setTransform(tf("map", "base_link", 1.0, 2.0, M_PI / 2, 10.0), "test");
  buffer.setTransform(tf("map", "base_link", 1.0, 3.0, M_PI / 2, 11.0), "test");
  buffer.setTransform(tf("base_link", "ant_left", 0.25, 0.1, M_PI / 4, 0.0), "test", true);
  RfidInventory msg;
  msg.header.stamp = ros::Time(10.5);
  msg.header.frame_id = "base_link";
  msg.antennas = {0, 1, 5};
  RfidReading r;
  r.tag_id = "x";
  r.antenna = 0;
  msg.readings.push_back(r);

  const AntennaLookup lookup = lookupAntennas(buffer, config, msg);
  ASSERT_EQ(lookup.missing_tf, std::vector<int>{1});
  ASSERT_EQ(lookup.problems.size(), 1u);
  EXPECT_NE(lookup.problems[0].find("ant_right"), std::string::npos);
  ASSERT_EQ(lookup.antennas.size(), 2u);  // antenna 0 and the unknown 5 (for the tracker to count)
  const core::CycleAntenna& left = lookup.antennas[0];
  // base_link interpolated at 10.5 s: (1.0, 2.5, 90 deg); the mount rotated by 90 deg.
  EXPECT_NEAR(left.pose_in_map.x, 1.0 - 0.1, 1e-9);
  EXPECT_NEAR(left.pose_in_map.y, 2.5 + 0.25, 1e-9);
  EXPECT_NEAR(left.pose_in_map.phi, M_PI / 2 + M_PI / 4, 1e-9);
  EXPECT_EQ(lookup.antennas[1].antenna, 5);

  const core::InventoryCycle c = toCycle(msg, lookup.antennas);
  EXPECT_DOUBLE_EQ(c.stamp_s, 10.5);
  ASSERT_EQ(c.reads.size(), 1u);
  EXPECT_EQ(c.reads[0].tag_id, "x");
  const RfidInventory back = toMsg(c, "base_link", 0.1);
  EXPECT_EQ(back.readings.size(), 1u);
  EXPECT_EQ(back.antennas.size(), 2u);
}

TEST(RosConversions, PlanarPosesAndCovariancesRoundTrip)
{
  // A yaw past +-90 deg, where a sign slip in the quaternion formula would show.
  const geometry_msgs::Pose msg = toPoseMsg(1.5, -2.0, 2.5);
  const TPose2D p = toPose2D(msg);
  EXPECT_DOUBLE_EQ(p.x, 1.5);
  EXPECT_DOUBLE_EQ(p.y, -2.0);
  EXPECT_NEAR(p.phi, 2.5, 1e-12);
  // From tf2's own quaternion, about z only.
  geometry_msgs::Pose q;
  tf2::Quaternion t;
  t.setRPY(0.0, 0.0, -3.0);
  q.orientation.x = t.x();
  q.orientation.y = t.y();
  q.orientation.z = t.z();
  q.orientation.w = t.w();
  EXPECT_NEAR(toPose2D(q).phi, -3.0, 1e-12);

  Eigen::Matrix3d c;
  c << 0.04, 0.01, 0.002, 0.01, 0.09, -0.003, 0.002, -0.003, 0.01;
  const geometry_msgs::PoseWithCovariance w = toPoseWithCovariance(p, c);
  EXPECT_TRUE(xyYawCovariance(w.covariance).isApprox(c, 1e-15));
  EXPECT_DOUBLE_EQ(w.covariance[14], 1e6);  // z: not observed
}

TEST(InventoryConversions, DescribedTagsAreThoseWhoseMemoryDecodes)
{
  core::TagDescription chair;
  chair.kind = core::TagKind::kObstacle;
  chair.radius_m = 0.32;
  const auto bytes = core::encodeTagMemory(chair);
  RfidInventory msg;
  RfidReading good, unread, broken;
  good.tag_id = "20000001";
  good.memory.assign(bytes.begin(), bytes.end());
  unread.tag_id = "20000002";  // read without its memory this cycle
  broken.tag_id = "20000003";
  broken.memory.assign(bytes.begin(), bytes.end());
  broken.memory[5] ^= 0xFF;  // fails the memory's CRC
  msg.readings = {good, unread, broken};
  const auto described = describedTags(msg);
  ASSERT_EQ(described.size(), 1u);
  ASSERT_EQ(described.count("20000001"), 1u);
  EXPECT_NEAR(described.at("20000001").radius_m, 0.32, 0.01);
}

namespace
{

/// A rectified pair's camera_info: 640 x 480, fx 810, 12 cm baseline (right: Tx = -fx * b).
sensor_msgs::CameraInfo rectifiedInfo(bool right)
{
  sensor_msgs::CameraInfo info;
  info.width = 640;
  info.height = 480;
  info.K = {810.0, 0.0, 319.5, 0.0, 810.0, 239.5, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {810.0, 0.0, 319.5, right ? -810.0 * 0.12 : 0.0, 0.0, 810.0, 239.5, 0.0, 0.0,
            0.0,   1.0, 0.0};
  return info;
}

sensor_msgs::Image bgrImage(int width, int height)
{
  return *cv_bridge::CvImage(std_msgs::Header(), "bgr8",
                             cv::Mat(height, width, CV_8UC3, cv::Scalar(10, 20, 30)))
              .toImageMsg();
}

}  // namespace

TEST(PerceptionConversions, TheRateCapSkipsFramesTooSoonAfterTheLast)
{
  const ros::Time last(10.0);
  EXPECT_FALSE(aboveRateCap(ros::Time(10.1), ros::Time(), 5.0)) << "none processed yet";
  EXPECT_TRUE(aboveRateCap(ros::Time(10.1), last, 5.0));
  EXPECT_FALSE(aboveRateCap(ros::Time(10.2), last, 5.0));
  EXPECT_FALSE(aboveRateCap(ros::Time(9.0), last, 5.0)) << "a bag played again";
}

TEST(PerceptionConversions, AStereoMessageSetBecomesARectifiedPairOrSaysWhyNot)
{
  StereoRectifier rectifier;
  StereoCalibration calib;
  cv::Mat left, right;
  const sensor_msgs::CameraInfo li = rectifiedInfo(false), ri = rectifiedInfo(true);
  EXPECT_EQ(stereoPairFromMsgs(bgrImage(640, 480), li, bgrImage(640, 480), ri, rectifier, calib,
                               left, right),
            "");
  EXPECT_NEAR(calib.baseline_m, 0.12, 1e-12);
  EXPECT_DOUBLE_EQ(calib.camera.fx, 810.0);
  EXPECT_FALSE(calib.needs_rectification);
  ASSERT_EQ(left.size(), cv::Size(640, 480));
  EXPECT_EQ(left.type(), CV_8UC3);
  EXPECT_EQ(left.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
  // A right image of another size than its info says.
  const std::string why = stereoPairFromMsgs(bgrImage(640, 480), li, bgrImage(320, 240), ri,
                                             rectifier, calib, left, right);
  EXPECT_NE(why.find("right"), std::string::npos) << why;
  // Swapped infos: a negative baseline.
  EXPECT_NE(stereoPairFromMsgs(bgrImage(640, 480), ri, bgrImage(640, 480), li, rectifier, calib,
                               left, right),
            "");
}

TEST(NavigationConversions, TheNearFieldsRangeReadsAsRep117Says)
{
  sensor_msgs::Range r;
  r.header.frame_id = "base_link";
  r.min_range = 0.38f;
  r.max_range = 2.5f;
  r.range = 1.25f;
  std::string why;
  EXPECT_NEAR(*nearFieldAheadM(r, "base_link", &why), 1.25, 1e-6);
  r.range = -std::numeric_limits<float>::infinity();
  EXPECT_NEAR(*nearFieldAheadM(r, "base_link", &why), 0.38, 1e-6)
      << "-inf: nearer than min_range, so at least that near";
  r.range = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(std::isinf(*nearFieldAheadM(r, "base_link", &why))) << "+inf: nothing in range";
  r.range = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(nearFieldAheadM(r, "base_link", &why));
  EXPECT_NE(why.find("NaN"), std::string::npos);
  r.range = 1.0f;
  r.header.frame_id = "camera_link";
  EXPECT_FALSE(nearFieldAheadM(r, "base_link", &why));
  EXPECT_NE(why.find("camera_link"), std::string::npos) << why;
}

TEST(NavigationConversions, AvoidanceMarkersGiveBackCentreRadiusAndVelocity)
{
  core::CircularObstacle table{"table", 3.0, -0.4, 0.67, 0.10, 0.0, 0.0, {}};
  core::CircularObstacle walker{"visitor", 5.0, 0.2, 0.25, 0.15, -0.6, 0.1, {}};
  const visualization_msgs::MarkerArray markers =
      toAvoidanceMarkers({table, walker}, "map", ros::Time(1.0));
  // A DELETEALL, two discs and one arrow: the table does not move.
  ASSERT_EQ(markers.markers.size(), 4u);
  const std::vector<core::CircularObstacle> back = fromAvoidanceMarkers(markers);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR(back[0].x_m, 3.0, 1e-9);
  EXPECT_NEAR(back[0].y_m, -0.4, 1e-9);
  EXPECT_NEAR(back[0].radius_m, 0.77, 1e-9) << "R = r + r_err";
  EXPECT_FALSE(back[0].moving());
  EXPECT_NEAR(back[1].radius_m, 0.40, 1e-9);
  EXPECT_NEAR(back[1].vx_mps, -0.6, 1e-9);
  EXPECT_NEAR(back[1].vy_mps, 0.1, 1e-9);
}

TEST(NavigationConversions, AFootprintBoxIsDrawnGrownByItsErrorsOverItsDisc)
{
  core::CircularObstacle table{"table", 3.0, -0.4, 0.67, 0.10, 0.0, 0.0, {}};
  table.box = core::FootprintBox{0.62, 0.35, 0.3, 0.08, 0.04};
  const visualization_msgs::MarkerArray markers =
      toAvoidanceMarkers({table}, "map", ros::Time(1.0));
  ASSERT_EQ(markers.markers.size(), 3u) << "a DELETEALL, the disc, the box";
  const visualization_msgs::Marker& box = markers.markers[2];
  EXPECT_EQ(box.ns, kAvoidanceBoxNs);
  EXPECT_EQ(box.type, visualization_msgs::Marker::CUBE);
  EXPECT_EQ(box.id, markers.markers[1].id);
  EXPECT_NEAR(box.scale.x, 2.0 * (0.62 + 0.08), 1e-9);
  EXPECT_NEAR(box.scale.y, 2.0 * (0.35 + 0.04), 1e-9);
  EXPECT_NEAR(2.0 * std::atan2(box.pose.orientation.z, box.pose.orientation.w), 0.3, 1e-9);
  EXPECT_EQ(fromAvoidanceMarkers(markers).size(), 1u) << "the box is no second obstacle";
}

TEST(AvoidanceFeeds, AStereoMeasuredTableIsAvoidedByItsFootprintTurnedAsMeasured)
{
  core::NavigatorConfig config;
  core::AvoidanceSupervisor supervisor(
      config, {core::CorridorStrip{core::PathPoint{0.0, 0.0}, core::PathPoint{16.0, 0.0}, 1.165}});
  AvoidanceFeeds feeds(supervisor, "map");
  core::TagDescription described;
  described.kind = core::TagKind::kObstacle;
  described.object_class = core::ObjectClass::kTable;
  described.footprint_length_m = 1.2;
  described.footprint_width_m = 0.6;
  described.radius_m = 0.68;
  const auto bytes = core::encodeTagMemory(described);
  RfidInventory inventory;
  RfidReading reading;
  reading.tag_id = "20000003";
  reading.memory.assign(bytes.begin(), bytes.end());
  inventory.readings.push_back(reading);
  feeds.onInventory(inventory);

  DetectedObjectArray obstacles;
  obstacles.header.stamp = ros::Time(1.0);
  obstacles.header.frame_id = "map";
  DetectedObject table;
  table.tag_id = "20000003";
  table.radius_m = 0.68f;
  // In the middle of the corridor, turned by 0.3 rad, yaw known to 0.05 rad (1 sigma).
  table.pose = toPoseWithCovariance(mrpt::math::TPose2D(5.0, 0.0, 0.3),
                                    Eigen::Vector3d(0.0025, 0.0004, 0.0025).asDiagonal());
  obstacles.objects = {table};
  feeds.onObstacles(obstacles);
  const std::vector<core::CircularObstacle> avoided = supervisor.obstacles(1.0);
  ASSERT_EQ(avoided.size(), 1u);
  const core::FootprintBox expected = core::footprintWithin(0.6, 0.3, 0.3, 0.1);
  ASSERT_TRUE(avoided[0].box.known());
  EXPECT_NEAR(avoided[0].box.yaw_rad, 0.3, 1e-6);
  EXPECT_NEAR(avoided[0].box.half_length_m, expected.half_length_m, 1e-6);
  EXPECT_NEAR(avoided[0].box.half_width_m, expected.half_width_m, 1e-6);
  EXPECT_GT(avoided[0].box.error_length_m, avoided[0].box.error_width_m)
      << "the position is less certain along x than along y";
}

TEST(AvoidanceFeeds, ObstaclesNeedTheirMemoryForRAndPeopleGetRFromTheirWidth)
{
  core::NavigatorConfig config;
  core::AvoidanceSupervisor supervisor(
      config, {core::CorridorStrip{core::PathPoint{0.0, 0.0}, core::PathPoint{16.0, 0.0}, 1.165}});
  AvoidanceFeeds feeds(supervisor, "map");
  const auto find = [&](const std::string& id) {
    for (const core::CircularObstacle& o : supervisor.obstacles(1.0))
      if (o.id == id) return std::optional<core::CircularObstacle>(o);
    return std::optional<core::CircularObstacle>();
  };

  TagEstimateArray estimates;
  estimates.header.stamp = ros::Time(1.0);
  estimates.header.frame_id = "map";
  TagEstimate chair;
  chair.tag_id = "20000001";
  chair.kind = TagEstimate::KIND_OBSTACLE;
  chair.state = TagEstimate::STATE_CONVERGED;
  chair.area90_m2 = 0.2f;
  chair.pose = toPoseWithCovariance(mrpt::math::TPose2D(5.0, 0.5, 0.0),
                                    Eigen::Vector3d(0.01, 0.01, 1.0).asDiagonal());
  TagEstimate lost = chair;
  lost.tag_id = "20000002";
  lost.state = TagEstimate::STATE_LOST;
  estimates.estimates = {chair, lost};
  feeds.onEstimates(estimates);
  EXPECT_FALSE(find("20000001")) << "no memory read yet: no r to avoid";

  core::TagDescription described;
  described.kind = core::TagKind::kObstacle;
  described.radius_m = 0.32;
  const auto bytes = core::encodeTagMemory(described);
  RfidInventory inventory;
  for (const char* id : {"20000001", "20000002"}) {
    RfidReading reading;
    reading.tag_id = id;
    reading.memory.assign(bytes.begin(), bytes.end());
    inventory.readings.push_back(reading);
  }
  feeds.onInventory(inventory);
  feeds.onEstimates(estimates);
  const auto avoided = find("20000001");
  ASSERT_TRUE(avoided);
  EXPECT_NEAR(avoided->radius_m, 0.32, 0.01);
  EXPECT_NEAR(avoided->x_m, 5.0, 1e-6);
  EXPECT_FALSE(find("20000002")) << "a lost tag is not avoided";

  DetectedObjectArray people;
  people.header.stamp = ros::Time(1.0);
  people.header.frame_id = "map";
  DetectedObject narrow, wide;
  narrow.tag_id = "30000001";
  narrow.width_m = 0.3f;  // seen edge-on
  narrow.stereo_pose = toPoseWithCovariance(mrpt::math::TPose2D(8.0, 0.0, 0.0),
                                            Eigen::Vector3d(0.0025, 0.0025, 1.0).asDiagonal());
  wide = narrow;
  wide.tag_id = "30000002";
  wide.width_m = 0.8f;
  wide.stereo_pose.pose.position.x = 11.0;
  people.objects = {narrow, wide};
  feeds.onPeople(people);
  ASSERT_TRUE(find("30000001"));
  EXPECT_NEAR(find("30000001")->radius_m, 0.25, 1e-6) << "at least 0.25 m";
  ASSERT_TRUE(find("30000002"));
  EXPECT_NEAR(find("30000002")->radius_m, 0.4, 1e-6) << "half the width";
  EXPECT_NEAR(find("30000002")->x_m, 11.0, 1e-6) << "the stereo pose, not the fused one";

  // Frames that looked at x 7-9 and found nobody: the track predicted there goes, the one at
  // x 11 stays.
  geometry_msgs::PolygonStamped searched;
  searched.header.frame_id = "map";
  for (const auto& [x, y] :
       {std::pair{7.0, -0.8}, std::pair{9.0, -0.8}, std::pair{9.0, 0.8}, std::pair{7.0, 0.8}}) {
    geometry_msgs::Point32 q;
    q.x = static_cast<float>(x);
    q.y = static_cast<float>(y);
    searched.polygon.points.push_back(q);
  }
  for (int i = 1; i <= config.person_tracks.misses_to_drop; ++i) {
    searched.header.stamp = ros::Time(1.0 + 0.2 * i);
    feeds.onPeopleSearched(searched);
  }
  EXPECT_FALSE(find("30000001"));
  EXPECT_TRUE(find("30000002"));
}

TEST(AvoidanceFeeds, LeaveOutWhatComesInAnotherFrameThanTheMapsAndCountIt)
{
  ros::Time::init();  // the warning is throttled on ROS time
  core::NavigatorConfig config;
  core::AvoidanceSupervisor supervisor(
      config, {core::CorridorStrip{core::PathPoint{0.0, 0.0}, core::PathPoint{16.0, 0.0}, 1.165}});
  AvoidanceFeeds feeds(supervisor, "map");
  DetectedObjectArray people;
  people.header.stamp = ros::Time(1.0);
  people.header.frame_id = "odom";  // a person 8 m ahead in odom is not 8 m ahead in the map
  DetectedObject person;
  person.tag_id = "30000001";
  person.width_m = 0.5f;
  person.stereo_pose = toPoseWithCovariance(mrpt::math::TPose2D(8.0, 0.0, 0.0),
                                            Eigen::Vector3d(0.0025, 0.0025, 1.0).asDiagonal());
  people.objects = {person};
  feeds.onPeople(people);
  feeds.onObstacles(people);
  TagEstimateArray estimates;
  estimates.header = people.header;
  feeds.onEstimates(estimates);
  geometry_msgs::PolygonStamped searched;
  searched.header.frame_id = "";  // no frame at all
  feeds.onPeopleSearched(searched);
  EXPECT_EQ(feeds.refused(), 4);
  EXPECT_TRUE(supervisor.obstacles(1.0).empty());

  people.header.frame_id = "map";
  feeds.onPeople(people);
  EXPECT_EQ(feeds.refused(), 4);
  EXPECT_EQ(supervisor.obstacles(1.0).size(), 1u);
}

TEST(AvoidanceFeeds, APersonTagsReadIsLookedForOnTheReadingAntennasSide)
{
  ros::Time::init();  // the warning is throttled on ROS time
  core::RouteNavigator navigator(
      core::loadTopologicalMap(std::string(RSN_SOURCE_DIR) + "/maps/corridor.topo.yaml"),
      core::RouteNavigatorParams{});
  const mrpt::math::TPose2D start(1.0, 0.0, 0.0);
  std::string why;
  ASSERT_EQ(navigator.start("F", start, &why), core::RouteStatus::kOk) << why;
  core::NavigatorConfig config;
  core::AvoidanceSupervisor supervisor(config, core::stripsOf(navigator.map()));
  // Antenna 0 looks 45 deg left, 1 45 deg right; 2 has no frame.
  AvoidanceFeeds feeds(supervisor, "map", [](int antenna) -> std::optional<double> {
    if (antenna == 0) return M_PI / 4;
    if (antenna == 1) return -M_PI / 4;
    return std::nullopt;
  });
  DetectedObjectArray people;
  people.header.stamp = ros::Time(1.0);
  people.header.frame_id = "map";
  DetectedObject visitor;
  visitor.tag_id = "30000001";
  visitor.width_m = 0.5f;
  visitor.stereo_pose = toPoseWithCovariance(mrpt::math::TPose2D(6.0, -0.85, 0.0),
                                             Eigen::Vector3d(0.0025, 0.0025, 1.0).asDiagonal());
  people.objects = {visitor};
  feeds.onPeople(people);

  core::TagDescription described;
  described.kind = core::TagKind::kPerson;
  const auto bytes = core::encodeTagMemory(described);
  RfidInventory inventory;
  inventory.header.stamp = ros::Time(3.0);
  RfidReading reading;
  reading.tag_id = "30000001";
  reading.antenna = 1;
  reading.memory.assign(bytes.begin(), bytes.end());
  inventory.readings = {reading};
  feeds.onInventory(inventory);
  const core::AvoidanceDecision d = supervisor.decide(navigator, start, 3.0);
  ASSERT_EQ(d.action, core::AvoidanceDecision::kStop) << d.why;
  ASSERT_TRUE(d.face_yaw_rad) << d.why;
  EXPECT_NEAR(*d.face_yaw_rad, -M_PI / 4, 1e-9) << d.why;
  EXPECT_EQ(feeds.unplacedReads(), 0);

  // Read by an antenna without a bearing (the memory came in the cycle before): left out.
  reading.antenna = 2;
  reading.memory.clear();
  inventory.readings = {reading};
  feeds.onInventory(inventory);
  EXPECT_EQ(feeds.unplacedReads(), 1);
}

TEST(RosConversions, StampedPlanarPosesCarryFrameStampAndPose)
{
  const mrpt::math::TPose2D pose(1.5, -2.0, 0.5);
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.04, 0.09, 0.01).asDiagonal();
  const geometry_msgs::PoseWithCovarianceStamped a =
      toPoseWithCovarianceStamped(pose, cov, "map", ros::Time(3.0));
  EXPECT_EQ(a.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(a.header.stamp.toSec(), 3.0);
  EXPECT_DOUBLE_EQ(a.pose.pose.position.x, 1.5);
  EXPECT_DOUBLE_EQ(a.pose.covariance[7], 0.09);
  const geometry_msgs::PoseStamped b = toPoseStamped(pose, "map", ros::Time(4.0));
  EXPECT_DOUBLE_EQ(b.pose.position.y, -2.0);
  EXPECT_NEAR(2.0 * std::atan2(b.pose.orientation.z, b.pose.orientation.w), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(b.header.stamp.toSec(), 4.0);
}
