// The landmark localizer on rendered corridor frames (the renderer is the truth model: its own
// geometry, supersampled prints, image noise): it looks only for the markers of landmarks the
// reader read, fixes the pose within centimetres from a prior decimetres off, moves fixes taken
// at an older image stamp forward by the odometry, and says why a frame gave no fix.
#include "rfid_stereo_nav/core/localization/landmark_localizer.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/nav/pose2d_ops.h"
#include "rfid_stereo_nav/core/sim/camera_mount.h"
#include "rfid_stereo_nav/core/sim/scene.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>

using namespace rfid_stereo_nav::core;

namespace
{

const World& corridor()
{
  static const World w = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  return w;
}

const CameraMount2D kMount{CameraMount{}.x_m, CameraMount{}.half_baseline_m, 0.0};

Eigen::Matrix3d covariance(double sigma_m, double sigma_rad)
{
  return Eigen::Vector3d(sigma_m * sigma_m, sigma_m * sigma_m, sigma_rad * sigma_rad).asDiagonal();
}

/// The tags of every landmark of @p nodes, as the reader would report them.
void readNodes(LandmarkLocalizer& loc, const std::vector<std::string>& nodes, double stamp_s)
{
  for (const auto& [tag_id, bytes] : corridor().tagMemories()) {
    TagDescription d;
    ASSERT_EQ(decodeTagMemory(std::vector<std::uint8_t>(bytes.begin(), bytes.end()), d),
              TagMemoryStatus::kOk);
    for (const WorldLandmarkTag& l : corridor().landmarks) {
      if (l.tag_id == tag_id && std::find(nodes.begin(), nodes.end(), l.node) != nodes.end())
        loc.onTagRead(tag_id, d, stamp_s);
    }
  }
}

struct Camera
{
  StereoCameraModel model;
  StereoRenderer renderer{model, RenderOptions{}};
  Scene scene = buildScene(corridor(), 0.0);
  PinholeIntrinsics intrinsics() const
  {
    return PinholeIntrinsics{model.fx(), model.fy(), model.cx(), model.cy(), model.baseline_m};
  }
  StereoFrame at(const mrpt::math::TPose2D& robot)
  {
    StereoFrame f;
    renderer.render(scene, leftOpticalInMap(robot.x, robot.y, robot.phi), f);
    return f;
  }
};

double positionError(const mrpt::math::TPose2D& a, const mrpt::math::TPose2D& b)
{
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

TEST(LandmarkLocalizer, FixesThePoseFromRenderedMarkers)
{
  Camera camera;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> lateral(-0.4, 0.4), yaw(-0.12, 0.12), x(4.6, 5.8);
  std::normal_distribution<double> off_m(0.0, 0.15), off_rad(0.0, 0.04);
  std::vector<double> errors_m, errors_deg, cf_errors_m;
  for (int i = 0; i < 12; ++i) {
    const mrpt::math::TPose2D truth(x(rng), lateral(rng), yaw(rng));
    const mrpt::math::TPose2D prior(truth.x + off_m(rng), truth.y + off_m(rng),
                                    truth.phi + off_rad(rng));
    LandmarkLocalizer loc(LandmarkLocalizerParams{}, prior, covariance(0.3, 0.1));
    readNodes(loc, {"C", "D"}, 0.0);
    loc.onOdometry(mrpt::math::TPose2D(0, 0, 0), 0.0);
    const StereoFrame f = camera.at(truth);
    const LandmarkFix fix =
        loc.onStereo(f.left, &f.right, camera.intrinsics(), kMount, {0, 0, 0}, 0.0);
    ASSERT_TRUE(fix.used) << i << ": " << fix.why_unused;
    EXPECT_EQ(fix.unused, FixUnused::kNone);
    EXPECT_GE(fix.measured.observations.size(), 3u);
    errors_m.push_back(positionError(fix.least_squares.pose, truth));
    errors_deg.push_back(std::abs(wrapAngle(fix.least_squares.pose.phi - truth.phi)) * 180 / M_PI);
    if (fix.closed_form && fix.closed_form->status == PoseStatus::kOk)
      cf_errors_m.push_back(positionError(fix.closed_form->pose, truth));
    // The fused estimate is much nearer the truth than the prior was.
    EXPECT_LT(positionError(loc.pose(), truth), 0.5 * positionError(prior, truth) + 0.02) << i;
  }
  std::sort(errors_m.begin(), errors_m.end());
  std::sort(errors_deg.begin(), errors_deg.end());
  std::printf(
      "least squares: median %.4f m, worst %.4f m, median %.3f deg; closed form in %zu of "
      "12 frames\n",
      errors_m[6], errors_m.back(), errors_deg[6], cf_errors_m.size());
  EXPECT_LT(errors_m[6], 0.02);
  EXPECT_LT(errors_m.back(), 0.06);
  EXPECT_LT(errors_deg[6], 0.5);
}

TEST(LandmarkLocalizer, LooksOnlyForMarkersTheReaderRead)
{
  Camera camera;
  const mrpt::math::TPose2D truth(5.2, 0.1, 0.05);
  LandmarkLocalizer loc(LandmarkLocalizerParams{}, truth, covariance(0.1, 0.05));
  const StereoFrame f = camera.at(truth);
  LandmarkFix fix = loc.onStereo(f.left, &f.right, camera.intrinsics(), kMount, {0, 0, 0}, 0.0);
  EXPECT_FALSE(fix.used);
  EXPECT_NE(fix.why_unused.find("no landmark"), std::string::npos) << fix.why_unused;
  EXPECT_EQ(fix.unused, FixUnused::kNoLandmarkRead);

  // An obstacle's tag is not a landmark.
  TagDescription chair;
  chair.kind = TagKind::kObstacle;
  chair.marker_id = 5;
  EXPECT_FALSE(loc.onTagRead("20000001", chair, 0.0));
  readNodes(loc, {"D"}, 0.0);
  const std::vector<int> expected = loc.expectedMarkers(1.0);
  EXPECT_EQ(expected, (std::vector<int>{41, 42, 43, 44}));
  fix = loc.onStereo(f.left, &f.right, camera.intrinsics(), kMount, {0, 0, 0}, 1.0);
  for (const LandmarkObservation& o : fix.measured.observations)
    EXPECT_EQ(o.tag_id.substr(0, 6), "100004") << "a marker of node C was used";
  EXPECT_GT(fix.found.rejected_not_expected, 0) << "C's markers are in view too";
  EXPECT_EQ(fix.used, fix.unused == FixUnused::kNone) << fix.why_unused;
  // Read long ago: no longer looked for.
  EXPECT_TRUE(loc.expectedMarkers(10.0).empty());
}

TEST(LandmarkLocalizer, KeepsLookingForALandmarkReadAgainWithoutItsMemory)
{
  // The reader's driver attaches a tag's memory only every few seconds; the reads between
  // still say the tag is near.
  LandmarkLocalizer loc(LandmarkLocalizerParams{}, {11.0, 0.0, 0.0}, covariance(0.1, 0.05));
  EXPECT_FALSE(loc.onTagSeen("10000401", 0.0)) << "never described: it cannot be placed";
  EXPECT_TRUE(loc.expectedMarkers(0.0).empty());
  readNodes(loc, {"D"}, 0.0);
  const double timeout_s = LandmarkLocalizerParams{}.landmark_timeout_s;
  EXPECT_TRUE(loc.onTagSeen("10000401", 8.0));
  EXPECT_TRUE(loc.onTagSeen("10000401", 3.0)) << "a late, older read is still a read";
  EXPECT_EQ(loc.expectedMarkers(8.0 + timeout_s - 0.5), (std::vector<int>{41}));
  EXPECT_TRUE(loc.expectedMarkers(8.0 + timeout_s + 0.5).empty());
}

TEST(LandmarkLocalizer, MovesAnOlderFixForwardByTheOdometry)
{
  Camera camera;
  // The robot at 5.0 when the image was taken; it has driven 0.5 m on since (odometry).
  const mrpt::math::TPose2D at_image(5.0, 0.0, 0.0), now(5.5, 0.0, 0.0);
  LandmarkLocalizer loc(LandmarkLocalizerParams{}, mrpt::math::TPose2D(4.8, 0.2, 0.03),
                        covariance(0.3, 0.1));
  readNodes(loc, {"C"}, 0.0);
  loc.onOdometry(mrpt::math::TPose2D(10.0, 0.0, 0.0), 0.0);
  EXPECT_TRUE(loc.onOdometry(mrpt::math::TPose2D(10.5, 0.0, 0.0), 1.0));
  EXPECT_FALSE(loc.onOdometry(mrpt::math::TPose2D(11.0, 0.0, 0.0), 0.5));  // back in time
  const StereoFrame f = camera.at(at_image);
  const LandmarkFix fix = loc.onStereo(f.left, &f.right, camera.intrinsics(), kMount,
                                       mrpt::math::TPose2D(10.0, 0.0, 0.0), 0.0);
  ASSERT_TRUE(fix.used) << fix.why_unused;
  EXPECT_LT(positionError(fix.least_squares.pose, at_image), 0.03);
  EXPECT_LT(positionError(loc.pose(), now), 0.05);
  // REP 105: map -> odom composed with odom -> base_link is the estimate.
  const mrpt::math::TPose2D composed =
      composePose(loc.mapToOdom(), mrpt::math::TPose2D(10.5, 0.0, 0.0));
  EXPECT_NEAR(composed.x, loc.pose().x, 1e-9);
  EXPECT_NEAR(composed.y, loc.pose().y, 1e-9);
}

TEST(LandmarkObservations, ACarriedMarkerIsWhereTheCameraNowSeesIt)
{
  // A tag at (4, 1) in the map, seen from base_link at (1, 0, 0.3), then from (2, -0.5, -0.4);
  // odom differs from the map by a rotation and a shift, which must not matter.
  const mrpt::math::TPose2D map_to_odom(3.0, -1.0, 1.1);
  const mrpt::math::TPose2D then(1.0, 0.0, 0.3), now(2.0, -0.5, -0.4);
  const auto seen = [&](const mrpt::math::TPose2D& base) {
    const mrpt::math::TPose2D p = composePose(inversePose(composePose(base, kMount.pose())),
                                              mrpt::math::TPose2D(4.0, 1.0, 0.0));
    return std::make_pair(std::atan2(p.y, p.x), std::hypot(p.x, p.y));
  };
  RememberedObservation r;
  r.observation.tag_id = "t";
  std::tie(r.observation.bearing_rad, r.observation.range_m) = seen(then);
  r.observation.sigma_range_m = 0.05;
  r.odom_at_image = composePose(inversePose(map_to_odom), then);
  const LandmarkObservation o =
      carriedForward(r, composePose(inversePose(map_to_odom), now), kMount);
  const auto [bearing, range] = seen(now);
  EXPECT_NEAR(o.bearing_rad, bearing, 1e-9);
  EXPECT_NEAR(o.range_m, range, 1e-9);
  EXPECT_GT(o.sigma_bearing_rad, 0.05 / o.range_m - 1e-9);
  r.observation.range_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(carriedForward(r, now, kMount), std::invalid_argument);
}

TEST(LandmarkLocalizer, CarriesRecentMarkersForwardToCompleteTheClosedFormsFourTags)
{
  Camera camera;
  // Turned left, then right, 0.5 m on (1.25 s at 0.4 m/s): each frame holds one wall's pair
  // of node C, never all four.
  const mrpt::math::TPose2D first(5.0, 0.2, 0.25), second(5.5, -0.2, -0.25);
  const mrpt::math::TPose2D odom_first(1.0, 2.0, 0.5);  // odom is anywhere: only increments
  const mrpt::math::TPose2D odom_second =
      composePose(odom_first, composePose(inversePose(first), second));
  for (const double memory_s : {3.0, 0.0}) {
    LandmarkLocalizerParams p;
    p.closed_form_memory_s = memory_s;
    LandmarkLocalizer loc(p, first, covariance(0.05, 0.02));
    readNodes(loc, {"C"}, 0.0);
    StereoFrame f = camera.at(first);
    const LandmarkFix a =
        loc.onStereo(f.left, &f.right, camera.intrinsics(), kMount, odom_first, 0.0);
    ASSERT_GE(a.measured.observations.size(), 2u);
    EXPECT_FALSE(a.closed_form.has_value());
    f = camera.at(second);
    const LandmarkFix b =
        loc.onStereo(f.left, &f.right, camera.intrinsics(), kMount, odom_second, 1.25);
    ASSERT_GE(b.measured.observations.size(), 2u);
    ASSERT_LT(b.measured.observations.size(), 4u);
    if (memory_s == 0.0) {
      EXPECT_FALSE(b.closed_form.has_value()) << "this frame alone has no four tags";
      continue;
    }
    ASSERT_TRUE(b.closed_form.has_value());
    EXPECT_GE(b.closed_form_carried, 1);
    ASSERT_EQ(b.closed_form->status, PoseStatus::kOk) << b.closed_form->detail;
    EXPECT_LT(positionError(b.closed_form->pose, second), 0.1);
    EXPECT_LT(std::abs(wrapAngle(b.closed_form->pose.phi - second.phi)), 0.02);
  }
}

TEST(LandmarkLocalizer, ForgetsRememberedMarkersWhenTheClockGoesBack)
{
  Camera camera;
  // As above, but the second frame is stamped before the first (a bag played again): the
  // first frame's markers are not carried into it, so its pair alone makes no closed form.
  const mrpt::math::TPose2D first(5.0, 0.2, 0.25), second(5.5, -0.2, -0.25);
  const mrpt::math::TPose2D odom_first(1.0, 2.0, 0.5);
  const mrpt::math::TPose2D odom_second =
      composePose(odom_first, composePose(inversePose(first), second));
  LandmarkLocalizer loc(LandmarkLocalizerParams{}, first, covariance(0.05, 0.02));
  readNodes(loc, {"C"}, 10.0);
  StereoFrame f = camera.at(first);
  ASSERT_GE(loc.onStereo(f.left, &f.right, camera.intrinsics(), kMount, odom_first, 10.0)
                .measured.observations.size(),
            2u);
  readNodes(loc, {"C"}, 8.75);
  f = camera.at(second);
  const LandmarkFix b =
      loc.onStereo(f.left, &f.right, camera.intrinsics(), kMount, odom_second, 8.75);
  ASSERT_GE(b.measured.observations.size(), 2u);
  ASSERT_LT(b.measured.observations.size(), 4u);
  EXPECT_FALSE(b.closed_form.has_value()) << "carried " << b.closed_form_carried;
}

TEST(LandmarkLocalizer, AFarFixIsRejectedByTheGate)
{
  Camera camera;
  const mrpt::math::TPose2D truth(5.2, 0.0, 0.0);
  // Believes itself 2 m away, very sure of it: the fix disagrees beyond the gate.
  LandmarkLocalizer loc(LandmarkLocalizerParams{}, mrpt::math::TPose2D(3.2, 0.0, 0.0),
                        covariance(0.05, 0.02));
  readNodes(loc, {"C"}, 0.0);
  const StereoFrame f = camera.at(truth);
  const LandmarkFix fix =
      loc.onStereo(f.left, &f.right, camera.intrinsics(), kMount, {0, 0, 0}, 0.0);
  EXPECT_EQ(fix.least_squares.status, PoseStatus::kOk);
  EXPECT_FALSE(fix.used);
  EXPECT_NE(fix.why_unused.find("gate"), std::string::npos) << fix.why_unused;
  EXPECT_EQ(fix.unused, FixUnused::kGated);
  EXPECT_NEAR(loc.pose().x, 3.2, 1e-9);
}

TEST(LandmarkLocalizer, SaysWhyAFrameWithTooFewMarkersGivesNoFix)
{
  Camera camera;
  const mrpt::math::TPose2D truth(5.2, 0.1, 0.05);
  LandmarkLocalizerParams params;
  params.min_markers = 9;  // more than two nodes' eight markers
  LandmarkLocalizer loc(params, truth, covariance(0.1, 0.05));
  readNodes(loc, {"C", "D"}, 0.0);
  const StereoFrame f = camera.at(truth);
  const LandmarkFix fix =
      loc.onStereo(f.left, &f.right, camera.intrinsics(), kMount, {0, 0, 0}, 0.0);
  EXPECT_FALSE(fix.used);
  EXPECT_FALSE(fix.measured.observations.empty());
  EXPECT_EQ(fix.unused, FixUnused::kTooFewMarkers) << fix.why_unused;
  EXPECT_STREQ(toString(fix.unused), "too few markers found");
}

TEST(LandmarkLocalizer, RejectsBadParameters)
{
  LandmarkLocalizerParams p;
  p.min_markers = 1;
  EXPECT_THROW(LandmarkLocalizer(p, {0, 0, 0}, covariance(0.1, 0.1)), ConfigError);
  p = LandmarkLocalizerParams{};
  p.landmark_timeout_s = 0.0;
  EXPECT_THROW(LandmarkLocalizer(p, {0, 0, 0}, covariance(0.1, 0.1)), ConfigError);
  p = LandmarkLocalizerParams{};
  p.closed_form_memory_s = -1.0;
  EXPECT_THROW(LandmarkLocalizer(p, {0, 0, 0}, covariance(0.1, 0.1)), ConfigError);
}

TEST(LandmarkFrameCounts, CountUsedUnusedAndSkippedFrames)
{
  LandmarkFrameCounts counts;
  LandmarkFix used;
  used.used = true;
  LandmarkFix gated;
  gated.unused = FixUnused::kGated;
  gated.measured.observations.resize(2);
  LandmarkFix empty;  // no marker found: no reason to count
  EXPECT_TRUE(counts.onFix(used));
  EXPECT_FALSE(counts.onFix(gated));
  EXPECT_FALSE(counts.onFix(empty));
  counts.onSkipped("no transform odom -> base_link: extrapolation");
  counts.onSkipped("no transform map -> odom: timeout");
  EXPECT_EQ(counts.frames, 3u);
  EXPECT_EQ(counts.fixes_used, 1u);
  EXPECT_EQ(counts.unused.size(), 1u);
  EXPECT_EQ(counts.unused.at(toString(FixUnused::kGated)), 1u);
  EXPECT_EQ(counts.skipped.at("no transform odom -> base_link"), 1u);
  EXPECT_EQ(counts.skipped.at("no transform map -> odom"), 1u);
}
