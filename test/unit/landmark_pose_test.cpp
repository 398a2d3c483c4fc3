// The landmark localization: the paper's closed form and the least-squares pose, on node A of
// maps/corridor.world.yaml. Measurements are simulated as a camera makes them, not with the
// estimators' own model: the tag is projected to a pixel column of a 640 px, 43 deg camera,
// disturbed by heavy-tailed (Student t) noise, quantised to the 1/8 px of a sub-pixel corner
// detector and turned back into a bearing; stereo ranges come from a disparity with t noise
// quantised to 1/16 px (the estimator assumes Gaussian bearings and ranges).
#include "rfid_stereo_nav/core/nav/closed_form_pose.h"
#include "rfid_stereo_nav/core/nav/least_squares_pose.h"
#include "rfid_stereo_nav/core/nav/pose2d_ops.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;

namespace
{

constexpr double kDeg = M_PI / 180.0;
constexpr double kWidthPx = 640.0;
const double kFx = 0.5 * kWidthPx / std::tan(21.5 * kDeg);  // 43 deg field of view: 812 px
constexpr double kBaselineM = 0.12;
constexpr double kPixelNoisePx = 0.35;      // scale of the t noise (sd 0.49 px with 4 dof)
constexpr double kDisparityNoisePx = 0.15;  // scale of the disparity's t noise (sd 0.21 px)

std::array<LandmarkObservation, 4> nodeTags(const std::string& node = "A")
{
  static const World world =
      loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  std::array<LandmarkObservation, 4> tags;
  for (const WorldLandmarkTag& t : world.landmarks) {
    if (t.node != node) continue;
    LandmarkObservation& o = tags[static_cast<std::size_t>(t.index - 1)];
    o.tag_id = t.tag_id;
    o.x_m = t.x_m;
    o.y_m = t.y_m;
    o.node_index = t.index;
  }
  return tags;
}

/// Exact bearings (and ranges) of @p tags from @p robot.
std::array<LandmarkObservation, 4> observe(std::array<LandmarkObservation, 4> tags,
                                           const TPose2D& robot, const CameraMount2D& mount)
{
  for (LandmarkObservation& t : tags) {
    t.bearing_rad = predictBearing(robot, mount, t.x_m, t.y_m);
    t.range_m = predictRange(robot, mount, t.x_m, t.y_m);
  }
  return tags;
}

/// The camera's measurement process (see the file comment). False when a tag is outside the
/// image.
bool observeNoisy(std::array<LandmarkObservation, 4>& tags, const TPose2D& robot,
                  const CameraMount2D& mount, std::mt19937& rng)
{
  std::student_t_distribution<double> t4(4.0);
  const double eighth = 1.0 / 8.0, sixteenth = 1.0 / 16.0;
  for (LandmarkObservation& t : tags) {
    const double bearing = predictBearing(robot, mount, t.x_m, t.y_m);
    const double range = predictRange(robot, mount, t.x_m, t.y_m);
    // Pixel column from the image centre; a tag on the left has a negative offset.
    double u = -kFx * std::tan(bearing);
    if (std::abs(bearing) >= M_PI / 2 || std::abs(u) > 0.5 * kWidthPx) return false;
    u = std::round((u + kPixelNoisePx * t4(rng)) / eighth) * eighth;
    t.bearing_rad = std::atan(-u / kFx);
    // The t's sd through d(bearing)/du = cos^2(bearing) / fx.
    t.sigma_bearing_rad =
        kPixelNoisePx * std::sqrt(2.0) * std::pow(std::cos(t.bearing_rad), 2) / kFx;
    double disparity = kFx * kBaselineM / (range * std::cos(bearing));  // depth along the axis
    disparity = std::round((disparity + kDisparityNoisePx * t4(rng)) / sixteenth) * sixteenth;
    const double depth = kFx * kBaselineM / disparity;
    t.range_m = depth / std::cos(t.bearing_rad);
    // sigma_z = z^2 sigma_d / (f B), and the range is the depth over cos(bearing).
    t.sigma_range_m = depth * depth * kDisparityNoisePx * std::sqrt(2.0) / (kFx * kBaselineM) /
                      std::cos(t.bearing_rad);
  }
  return true;
}

double positionError(const TPose2D& a, const TPose2D& b)
{
  return std::hypot(a.x - b.x, a.y - b.y);
}
double yawError(const TPose2D& a, const TPose2D& b) { return std::abs(wrapAngle(a.phi - b.phi)); }

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Robot poses before node A (base_link 2.5-5 m before tags 1 and 3, lateral -0.6..0.6 m,
/// yaw -15..15 deg), facing along +x.
std::vector<TPose2D> posesBeforeNodeA()
{
  std::vector<TPose2D> poses;
  for (double d = 2.5; d <= 5.0 + 1e-9; d += 0.5) {
    for (double lateral = -0.6; lateral <= 0.6 + 1e-9; lateral += 0.3) {
      for (double yaw = -15.0; yaw <= 15.0 + 1e-9; yaw += 7.5)
        poses.push_back({0.415 - d, lateral, yaw * kDeg});
    }
  }
  return poses;
}

TEST(ClosedFormPose, ExactBearingsRecoverThePoseBeforeTheNode)
{
  const CameraMount2D mount;
  for (const TPose2D& robot : posesBeforeNodeA()) {
    const ClosedFormResult r = closedFormPose(observe(nodeTags(), robot, mount), mount);
    ASSERT_EQ(r.status, PoseStatus::kOk) << r.detail << " at " << robot.asString();
    EXPECT_LT(positionError(r.pose, robot), 1e-6) << robot.asString();
    EXPECT_LT(yawError(r.pose, robot), 1e-6) << robot.asString();
    EXPECT_NEAR(r.corridor_width_m, 2.15, 1e-9);  // the brackets hold the tags 9 cm off each wall
    EXPECT_NEAR(r.tag_spacing_m, 1.17, 1e-9);
    // The camera approaches from the side of tag 1: the root below the node's middle.
    EXPECT_LT(r.local_y_m, 0.0);
  }
}

TEST(ClosedFormPose, ExactBearingsRecoverThePoseFromBeyondTheNode)
{
  // Driving the other way (yaw near pi) past tags 2 and 4 first: the other root, and the
  // heading across the +-pi wrap.
  const CameraMount2D mount;
  for (const TPose2D& before : posesBeforeNodeA()) {
    const TPose2D robot{2.0 - before.x, -before.y, wrapAngle(M_PI + before.phi)};
    const ClosedFormResult r = closedFormPose(observe(nodeTags(), robot, mount), mount);
    ASSERT_EQ(r.status, PoseStatus::kOk) << r.detail << " at " << robot.asString();
    EXPECT_LT(positionError(r.pose, robot), 1e-6) << robot.asString();
    EXPECT_LT(yawError(r.pose, robot), 1e-6) << robot.asString();
    EXPECT_GT(r.local_y_m, r.tag_spacing_m);
  }
}

TEST(ClosedFormPose, MirroredTagNumberingIsHandled)
{
  // Tags 3-4 on the left of tag 1 -> tag 2: the node-local frame is a mirror of the map's.
  const CameraMount2D mount;
  std::array<LandmarkObservation, 4> tags = nodeTags();
  std::swap(tags[0], tags[2]);
  std::swap(tags[1], tags[3]);
  const TPose2D robot{-3.0, 0.2, 8 * kDeg};
  const ClosedFormResult r = closedFormPose(observe(tags, robot, mount), mount);
  ASSERT_EQ(r.status, PoseStatus::kOk) << r.detail;
  EXPECT_LT(positionError(r.pose, robot), 1e-6);
  EXPECT_LT(yawError(r.pose, robot), 1e-6);
}

TEST(ClosedFormPose, PaperAnglesMatchTheGeometry)
{
  // alpha, beta and delta as the paper defines them, computed independently from the tags.
  const CameraMount2D mount;
  const TPose2D robot{-3.0, 0.3, 5 * kDeg};
  const TPose2D camera = composePose(robot, mount.pose());
  const auto dir = [&](double x, double y) { return std::atan2(y - camera.y, x - camera.x); };
  const ClosedFormResult r = closedFormPose(observe(nodeTags(), robot, mount), mount);
  ASSERT_EQ(r.status, PoseStatus::kOk);
  EXPECT_NEAR(r.alpha_rad, dir(0.415, 1.075) - dir(1.585, 1.075), 1e-12);
  EXPECT_NEAR(r.beta_rad, dir(1.585, -1.075) - dir(0.415, -1.075), 1e-12);
  EXPECT_NEAR(r.delta_rad, dir(0.415, 1.075) - camera.phi, 1e-12);
}

TEST(ClosedFormPose, NoisyBearingsOverManySeeds)
{
  // Error budget: the bearing sd is 0.49 px / 812 px = 0.6 mrad. At ~4 m the subtended angle
  // of one wall's pair changes by ~0.02 rad per metre of distance, so the along-track sd is
  // ~sqrt(2) 0.6 mrad / 0.02 rad/m / sqrt(2 walls) ~ 0.03 m; across-track it is a few mm.
  // Median position error ~0.8 sd of a 1-D normal: < 0.05 m. Worst of 200+ with t tails:
  // ~5 sd < 0.25 m. Yaw: the bearing sd plus position error over range: median < 0.3 deg.
  const CameraMount2D mount;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> dist(2.5, 5.0), lateral(-0.6, 0.6), yaw(-15.0, 15.0);
  std::vector<double> position, heading;
  int rejected = 0;
  while (position.size() < 300) {
    const TPose2D robot{0.415 - dist(rng), lateral(rng), yaw(rng) * kDeg};
    std::array<LandmarkObservation, 4> tags = nodeTags();
    if (!observeNoisy(tags, robot, mount, rng)) {
      ++rejected;
      continue;
    }
    const ClosedFormResult r = closedFormPose(tags, mount);
    ASSERT_EQ(r.status, PoseStatus::kOk) << r.detail << " at " << robot.asString();
    position.push_back(positionError(r.pose, robot));
    heading.push_back(yawError(r.pose, robot));
  }
  const double worst = *std::max_element(position.begin(), position.end());
  std::cout << "closed form, " << position.size() << " noisy views (" << rejected
            << " poses with a tag outside the image skipped): position median "
            << median(position) << " m, worst " << worst << " m; yaw median "
            << median(heading) / kDeg << " deg, worst "
            << *std::max_element(heading.begin(), heading.end()) / kDeg << " deg\n";
  EXPECT_LT(median(position), 0.05);
  EXPECT_LT(worst, 0.25);
  EXPECT_LT(median(heading), 0.3 * kDeg);
}

TEST(ClosedFormPose, SubtendedAngleNearZeroIsDegenerate)
{
  const CameraMount2D mount;
  auto tags = observe(nodeTags(), {-3.0, 0.0, 0.0}, mount);
  tags[1].bearing_rad = tags[0].bearing_rad - 1e-5;
  EXPECT_EQ(closedFormPose(tags, mount).status, PoseStatus::kDegenerate);
}

TEST(ClosedFormPose, CameraOnTheCircleThroughAllFourTagsIsDegenerate)
{
  // Then both inscribed-angle circles are that circle: concentric, no unique intersection.
  const CameraMount2D mount;
  const double radius = 0.5 * std::hypot(2.15, 1.17);
  const TPose2D camera{1.0 - radius, 0.0, 0.0};  // node A's centre is (1.0, 0)
  const TPose2D robot = composePose(camera, inversePose(mount.pose()));
  const ClosedFormResult r = closedFormPose(observe(nodeTags(), robot, mount), mount);
  EXPECT_EQ(r.status, PoseStatus::kDegenerate) << r.detail;
}

TEST(ClosedFormPose, TagBehindTheCamera)
{
  const CameraMount2D mount;
  // Measured: a bearing beyond 90 deg.
  auto tags = observe(nodeTags(), {-3.0, 0.0, 0.0}, mount);
  tags[2].bearing_rad = 1.7;
  EXPECT_EQ(closedFormPose(tags, mount).status, PoseStatus::kBehindCamera);
  // A robot between the tags: tags 1 and 3 are behind.
  EXPECT_EQ(closedFormPose(observe(nodeTags(), {0.6, 0.0, 0.0}, mount), mount).status,
            PoseStatus::kBehindCamera);
  // A non-positive range.
  tags = observe(nodeTags(), {-3.0, 0.0, 0.0}, mount);
  tags[0].range_m = -1.0;
  EXPECT_EQ(closedFormPose(tags, mount).status, PoseStatus::kBehindCamera);
}

TEST(ClosedFormPose, BearingsInTheWrongOrder)
{
  const CameraMount2D mount;
  const auto good = observe(nodeTags(), {-3.0, 0.2, 3 * kDeg}, mount);
  auto swapped = good;  // tags 1 and 2 confused
  std::swap(swapped[0].bearing_rad, swapped[1].bearing_rad);
  EXPECT_EQ(closedFormPose(swapped, mount).status, PoseStatus::kWrongOrder);
  swapped = good;  // the two walls confused
  std::swap(swapped[0].bearing_rad, swapped[2].bearing_rad);
  std::swap(swapped[1].bearing_rad, swapped[3].bearing_rad);
  EXPECT_EQ(closedFormPose(swapped, mount).status, PoseStatus::kWrongOrder);
  swapped = good;  // tags 2 and 4 confused: alpha and beta plausible, the geometry not
  std::swap(swapped[1].bearing_rad, swapped[3].bearing_rad);
  EXPECT_NE(closedFormPose(swapped, mount).status, PoseStatus::kOk);
}

TEST(ClosedFormPose, CirclesThatDoNotMeet)
{
  // alpha 0.1 rad: R1 = 5.9 m; beta 1.5 rad: R2 = 0.59 m, the second circle inside the first.
  auto tags = nodeTags();
  const double bearings[4] = {0.3, 0.2, -0.8, 0.7};
  for (std::size_t i = 0; i < 4; ++i) tags[i].bearing_rad = bearings[i];
  const ClosedFormResult r = closedFormPose(tags, CameraMount2D{});
  EXPECT_EQ(r.status, PoseStatus::kNoIntersection) << r.detail;
}

TEST(ClosedFormPose, TagsNotFormingARectangle)
{
  const CameraMount2D mount;
  const auto good = observe(nodeTags(), {-3.0, 0.0, 0.0}, mount);
  auto bad = good;
  bad[3].x_m += 0.2;  // tag 4 not opposite tag 2
  EXPECT_EQ(closedFormPose(bad, mount).status, PoseStatus::kBadGeometry);
  bad = good;
  bad[2] = bad[0];  // tag 3 on top of tag 1
  EXPECT_EQ(closedFormPose(bad, mount).status, PoseStatus::kBadGeometry);
  bad = good;  // tags of two different nodes
  bad[2].x_m += 3.0;
  bad[3].x_m += 3.0;
  EXPECT_EQ(closedFormPose(bad, mount).status, PoseStatus::kBadGeometry);
}

TEST(ClosedFormPose, NonFiniteInputThrows)
{
  auto tags = observe(nodeTags(), {-3.0, 0.0, 0.0}, CameraMount2D{});
  tags[1].bearing_rad = std::nan("");
  EXPECT_THROW(closedFormPose(tags, CameraMount2D{}), std::invalid_argument);
}

std::vector<LandmarkObservation> asVector(const std::array<LandmarkObservation, 4>& tags)
{
  return {tags.begin(), tags.end()};
}

TEST(LeastSquaresPose, ExactMeasurementsFromAnOffsetGuess)
{
  const CameraMount2D mount{0.2, 0.05, 2 * kDeg};
  for (const TPose2D& robot : posesBeforeNodeA()) {
    const TPose2D guess{robot.x + 0.4, robot.y - 0.3, robot.phi + 8 * kDeg};
    const PoseEstimate e =
        leastSquaresPose(asVector(observe(nodeTags(), robot, mount)), mount, guess);
    ASSERT_EQ(e.status, PoseStatus::kOk) << e.detail << " at " << robot.asString();
    EXPECT_LT(positionError(e.pose, robot), 1e-6);
    EXPECT_LT(yawError(e.pose, robot), 1e-6);
    EXPECT_LT(e.rms_normalised, 1e-3);
    EXPECT_EQ(e.residuals, 8);
  }
}

TEST(LeastSquaresPose, BearingsOnlyWithoutRanges)
{
  const CameraMount2D mount;
  const TPose2D robot{-3.5, -0.2, -6 * kDeg};
  auto obs = asVector(observe(nodeTags(), robot, mount));
  for (LandmarkObservation& o : obs) o.range_m = std::nan("");
  const PoseEstimate e = leastSquaresPose(obs, mount, {robot.x - 0.3, robot.y, robot.phi});
  ASSERT_EQ(e.status, PoseStatus::kOk) << e.detail;
  EXPECT_LT(positionError(e.pose, robot), 1e-6);
  EXPECT_EQ(e.residuals, 4);
}

TEST(LeastSquaresPose, NoisyMeasurementsBeatTheClosedFormAndTheCovarianceIsConsistent)
{
  const CameraMount2D mount;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> dist(2.5, 5.0), lateral(-0.6, 0.6), yaw(-15.0, 15.0);
  std::vector<double> cf_error, ls_error, ls_yaw;
  double nees_sum = 0.0;
  int converged_from_closed_form = 0;
  while (ls_error.size() < 300) {
    const TPose2D robot{0.415 - dist(rng), lateral(rng), yaw(rng) * kDeg};
    std::array<LandmarkObservation, 4> tags = nodeTags();
    if (!observeNoisy(tags, robot, mount, rng)) continue;
    const ClosedFormResult cf = closedFormPose(tags, mount);
    ASSERT_EQ(cf.status, PoseStatus::kOk) << cf.detail;
    const PoseEstimate e = localizeFromLandmarks(asVector(tags), mount, std::nullopt);
    ASSERT_EQ(e.status, PoseStatus::kOk) << e.detail;
    converged_from_closed_form += e.initial_from_closed_form ? 1 : 0;
    cf_error.push_back(positionError(cf.pose, robot));
    ls_error.push_back(positionError(e.pose, robot));
    ls_yaw.push_back(yawError(e.pose, robot));
    const Eigen::Vector3d err(e.pose.x - robot.x, e.pose.y - robot.y,
                              wrapAngle(e.pose.phi - robot.phi));
    nees_sum += err.dot(e.covariance.ldlt().solve(err));
  }
  const double nees = nees_sum / ls_error.size();
  std::cout << "least squares, 300 noisy views: position median " << median(ls_error)
            << " m (closed form " << median(cf_error) << " m), worst "
            << *std::max_element(ls_error.begin(), ls_error.end()) << " m; yaw median "
            << median(ls_yaw) / kDeg << " deg; mean NEES " << nees << " (3 expected)\n";
  EXPECT_EQ(converged_from_closed_form, 300);
  EXPECT_LE(median(ls_error), median(cf_error));
  // Mean NEES of 300 3-dof draws: 3 +- 0.14 if the covariance were exact; the simulated
  // noise is not Gaussian (t tails, quantisation), so allow a wide band that still catches a
  // covariance off by a factor of 2 in either direction.
  EXPECT_GT(nees, 1.5);
  EXPECT_LT(nees, 6.0);
}

TEST(LeastSquaresPose, TooFewLandmarks)
{
  const CameraMount2D mount;
  const TPose2D robot{-3.0, 0.0, 0.0};
  auto obs = asVector(observe(nodeTags(), robot, mount));
  obs.resize(2);
  for (LandmarkObservation& o : obs) o.range_m = std::nan("");
  EXPECT_EQ(leastSquaresPose(obs, mount, robot).status, PoseStatus::kTooFewLandmarks);
  obs.resize(1);
  obs[0].range_m = 3.0;
  EXPECT_EQ(leastSquaresPose(obs, mount, robot).status, PoseStatus::kTooFewLandmarks);
  EXPECT_EQ(leastSquaresPose({}, mount, robot).status, PoseStatus::kTooFewLandmarks);
  // Two tags with bearings and ranges are enough.
  auto two = asVector(observe(nodeTags(), robot, mount));
  two.resize(2);
  const PoseEstimate e = leastSquaresPose(two, mount, {robot.x + 0.2, robot.y + 0.1, 0.02});
  EXPECT_EQ(e.status, PoseStatus::kOk) << e.detail;
  EXPECT_LT(positionError(e.pose, robot), 1e-6);
}

TEST(LeastSquaresPose, CoincidentTagsAreIllConditioned)
{
  const CameraMount2D mount;
  const TPose2D robot{-3.0, 0.0, 0.0};
  auto obs = asVector(observe(nodeTags(), robot, mount));
  for (LandmarkObservation& o : obs) o.range_m = std::nan("");
  obs[1] = obs[0];
  obs[2] = obs[0];
  obs.resize(3);
  const PoseEstimate e = leastSquaresPose(obs, mount, robot);
  EXPECT_EQ(e.status, PoseStatus::kDegenerate) << e.detail;
  EXPECT_NE(e.detail.find("condition"), std::string::npos);
}

TEST(LeastSquaresPose, IterationLimitGivesNotConverged)
{
  const CameraMount2D mount;
  const TPose2D robot{-3.0, 0.1, 4 * kDeg};
  LeastSquaresParams one_step;
  one_step.max_iterations = 1;
  const PoseEstimate e = leastSquaresPose(asVector(observe(nodeTags(), robot, mount)), mount,
                                          {-2.0, 0.5, -5 * kDeg}, one_step);
  EXPECT_EQ(e.status, PoseStatus::kNotConverged) << e.detail;
}

TEST(LeastSquaresPose, TagBehindTheCamera)
{
  const CameraMount2D mount;
  auto obs = asVector(observe(nodeTags(), {-3.0, 0.0, 0.0}, mount));
  obs[3].bearing_rad = -2.0;
  EXPECT_EQ(leastSquaresPose(obs, mount, {-3.0, 0.0, 0.0}).status, PoseStatus::kBehindCamera);
}

TEST(LeastSquaresPose, HuberResistsAnOutlier)
{
  const CameraMount2D mount;
  const TPose2D robot{-3.0, 0.1, 4 * kDeg};
  auto obs = asVector(observe(nodeTags(), robot, mount));
  auto b = observe(nodeTags("B"), robot, mount);
  obs.insert(obs.end(), b.begin(), b.end());
  obs[2].bearing_rad += 0.03;  // 10 sigma: a mismatched corner
  LeastSquaresParams robust;
  robust.huber_threshold = 2.0;
  const PoseEstimate plain = leastSquaresPose(obs, mount, robot);
  const PoseEstimate huber = leastSquaresPose(obs, mount, robot, robust);
  ASSERT_EQ(plain.status, PoseStatus::kOk);
  ASSERT_EQ(huber.status, PoseStatus::kOk);
  EXPECT_LT(positionError(huber.pose, robot), 0.5 * positionError(plain.pose, robot));
}

TEST(LeastSquaresPose, LocalizeFallsBackToThePrior)
{
  const CameraMount2D mount;
  const TPose2D robot{-3.0, 0.1, 4 * kDeg};
  auto obs = asVector(observe(nodeTags(), robot, mount));
  for (LandmarkObservation& o : obs) o.node_index = 0;  // not known: no closed form
  const PoseEstimate e = localizeFromLandmarks(obs, mount, TPose2D{-2.8, 0.0, 0.0});
  ASSERT_EQ(e.status, PoseStatus::kOk) << e.detail;
  EXPECT_FALSE(e.initial_from_closed_form);
  EXPECT_LT(positionError(e.pose, robot), 1e-6);
  EXPECT_EQ(localizeFromLandmarks(obs, mount, std::nullopt).status, PoseStatus::kTooFewLandmarks);
}

TEST(PoseStatus, Names)
{
  EXPECT_STREQ(toString(PoseStatus::kOk), "ok");
  EXPECT_STREQ(toString(PoseStatus::kBehindCamera), "behind_camera");
  EXPECT_STREQ(toString(PoseStatus::kNotConverged), "not_converged");
}

}  // namespace
