// The people detector: the head-shoulder analysis on drawn silhouettes (a person's, a box's,
// a pole's), the trained model's file, and whole detections on rendered corridor scenes (the
// renderer is the truth model: its people are boxes and a sphere with textured clothes, not
// the detector's silhouettes) with the model shipped in launch/config.
#include "rfid_stereo_nav/core/perception/person_detector.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/perception/roi_depth.h"
#include "rfid_stereo_nav/core/sim/perception_scenes.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include "test_helpers.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

const PinholeCamera kHalfRes{405.0, 405.0, 159.5, 119.5};

/// A front view at 3 m (405 px focal: 135 px per metre): a 0.22 m head, 0.6 m shoulders.
cv::Mat personMask()
{
  cv::Mat m(200, 120, CV_8UC1, cv::Scalar(0));
  cv::ellipse(m, cv::Point(60, 18), cv::Size(15, 17), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  cv::rectangle(m, cv::Rect(54, 34, 12, 8), cv::Scalar(255), cv::FILLED);    // neck
  cv::rectangle(m, cv::Rect(20, 40, 80, 160), cv::Scalar(255), cv::FILLED);  // body and arms
  return m;
}

const std::string kModel = std::string(RSN_SOURCE_DIR) + "/launch/config/person_model.yaml";

}  // namespace

TEST(HeadShoulder, FindsTheHeadAndTheShouldersOfAPersonsSilhouette)
{
  const cv::Mat mask = personMask();
  const HeadShoulder hs = analyseHeadShoulder(mask, cv::Rect(100, 20, mask.cols, mask.rows), 3.0,
                                              kHalfRes, PersonDetectorParams{});
  ASSERT_TRUE(hs.valid) << hs.reject_reason;
  EXPECT_NEAR(hs.head_width_px, 30, 3);
  EXPECT_GE(hs.shoulder_width_px, 78);
  // The part starts at the top of the head and reaches 2.75 head widths down.
  EXPECT_EQ(hs.part.y, 21);
  EXPECT_NEAR(hs.part.height, 2.75 * hs.head_width_px, 1.0);
  for (const double h : hs.hu) EXPECT_TRUE(std::isfinite(h));
}

TEST(HeadShoulder, ABoxAndAPoleHaveNoHead)
{
  cv::Mat box(200, 120, CV_8UC1, cv::Scalar(0));
  cv::rectangle(box, cv::Rect(30, 0, 60, 200), cv::Scalar(255), cv::FILLED);  // 0.44 m wide
  const HeadShoulder b =
      analyseHeadShoulder(box, cv::Rect(0, 0, 120, 200), 3.0, kHalfRes, PersonDetectorParams{});
  EXPECT_FALSE(b.valid);
  EXPECT_NE(b.reject_reason.find("head width"), std::string::npos) << b.reject_reason;

  cv::Mat pole(200, 120, CV_8UC1, cv::Scalar(0));
  cv::rectangle(pole, cv::Rect(57, 0, 6, 60), cv::Scalar(255), cv::FILLED);  // 4 cm
  cv::rectangle(pole, cv::Rect(30, 60, 60, 140), cv::Scalar(255), cv::FILLED);
  const HeadShoulder p =
      analyseHeadShoulder(pole, cv::Rect(0, 0, 120, 200), 3.0, kHalfRes, PersonDetectorParams{});
  EXPECT_FALSE(p.valid);
}

TEST(PersonModel, RoundTripsThroughYamlAndBadFilesAreErrors)
{
  PersonModel m;
  m.hu_mean = {0.7, 2.1, 3.3, 4.2, 8.1, 5.2, 8.8};
  m.hu_stddev = {0.1, 0.5, 0.4, 0.6, 1.2, 0.9, 1.1};
  m.distance_threshold = 1.7;
  m.samples = 42;
  const std::string path = rfid_stereo_nav::test::writeTemp("person_model.yaml", "");
  savePersonModel(path, m, "a test");
  const PersonModel back = loadPersonModel(path);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(back.hu_mean[i], m.hu_mean[i]);
    EXPECT_DOUBLE_EQ(back.hu_stddev[i], m.hu_stddev[i]);
  }
  EXPECT_DOUBLE_EQ(back.distance_threshold, 1.7);
  EXPECT_EQ(back.samples, 42);

  const std::string six = rfid_stereo_nav::test::writeTemp(
      "bad_person_model.yaml",
      "hu_mean: [1, 2, 3, 4, 5, 6]\nhu_stddev: [1, 1, 1, 1, 1, 1, 1]\ndistance_threshold: 1\n");
  const std::string e = rfid_stereo_nav::test::configErrorOf([&] { loadPersonModel(six); });
  EXPECT_NE(e.find("bad_person_model.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("hu_mean"), std::string::npos) << e;
  const std::string zero = rfid_stereo_nav::test::writeTemp(
      "zero_person_model.yaml",
      "hu_mean: [1, 2, 3, 4, 5, 6, 7]\nhu_stddev: [1, 1, 0, 1, 1, 1, 1]\ndistance_threshold: 1\n");
  EXPECT_NE(rfid_stereo_nav::test::configErrorOf([&] { loadPersonModel(zero); }), "");
}

TEST(PersonDetector, BadParametersAndInputAreErrorsAndAnEmptyRegionFindsNothing)
{
  PersonDetectorParams p;
  p.downscale = 3;
  EXPECT_THROW(p.validate(), ConfigError);
  p = PersonDetectorParams{};
  p.open_px = 4;
  EXPECT_THROW(p.validate(), ConfigError);
  EXPECT_NO_THROW(PersonDetectorParams{}.validate());

  const PersonModel model = loadPersonModel(kModel);
  const cv::Mat depth(240, 320, CV_32FC1, cv::Scalar(3.0f));
  EXPECT_TRUE(
      detectPeople(depth, cv::Rect(), kHalfRes, Eigen::Isometry3d::Identity(), model).empty());
  EXPECT_TRUE(detectPeople(depth, cv::Rect(400, 300, 50, 50), kHalfRes,
                           Eigen::Isometry3d::Identity(), model)
                  .empty());
  EXPECT_THROW(detectPeople(cv::Mat(240, 320, CV_64FC1, cv::Scalar(3.0)), cv::Rect(0, 0, 50, 50),
                            kHalfRes, Eigen::Isometry3d::Identity(), model),
               std::invalid_argument);
}

TEST(RoiDepth, ShrinksTheCameraAndTheRegionConsistently)
{
  const PinholeCamera c = scaledCamera(PinholeCamera{810.0, 800.0, 319.5, 239.5}, 2);
  EXPECT_DOUBLE_EQ(c.fx, 405.0);
  EXPECT_DOUBLE_EQ(c.fy, 400.0);
  // Pixel centres kept: full-resolution pixels 0 and 1 average into pixel 0 (centre 0.5).
  EXPECT_DOUBLE_EQ(c.cx, 159.5);
  EXPECT_DOUBLE_EQ(c.cy, 119.5);
  EXPECT_EQ(scaledRoi(cv::Rect(11, 20, 10, 5), 2), cv::Rect(5, 10, 6, 3));  // outwards
  EXPECT_EQ(scaledRoi(cv::Rect(), 2), cv::Rect());
}

namespace
{

struct Detected
{
  bool found = false;
  int false_detections = 0;
  double error_m = 0.0;
};

Detected detectIn(const PerceptionSample& s, std::uint32_t seed, const PersonModel& model,
                  const PersonDetectorParams& params = {})
{
  const StereoCameraModel cam;
  const PinholeCamera pinhole{cam.fx(), cam.fy(), cam.cx(), cam.cy()};
  const Scene scene = buildScene(s.world, 0.0);
  StereoRenderer renderer(cam, RenderOptions{2.0, 0.05, seed});
  StereoFrame frame;
  renderer.render(scene, s.optical, frame);
  const double top = s.description.height_m + 0.15;
  const cv::Rect roi = regionOfInterest(s.region, s.description.radius_m, top, s.optical, pinhole,
                                        cv::Size(cam.width, cam.height), 10);
  const DisparityRange range = disparityRangeFor(s.region, s.description.radius_m, top, s.optical,
                                                 cam.fx(), cam.baseline_m, 4, 128);
  const RoiDepth depth = depthInRoi(frame.left, frame.right, roi, pinhole, cam.baseline_m, range,
                                    params.stereo, params.downscale);
  const int person = sceneObjectIndex(scene, s.subject_id);
  const cv::Rect truth = person >= 0 ? labelBox(frame.labels, person) : cv::Rect();
  Detected d;
  for (const PersonDetection& p :
       detectPeople(depth.depth_m, depth.roi, depth.camera, s.optical, model, params)) {
    const cv::Rect box(p.bbox.x * 2, p.bbox.y * 2, p.bbox.width * 2, p.bbox.height * 2);
    if (!d.found && matchesTruth(box, truth)) {
      d.found = true;
      d.error_m = std::hypot(p.x_m - s.true_x_m, p.y_m - s.true_y_m);
    } else {
      ++d.false_detections;
    }
  }
  return d;
}

}  // namespace

// Seeds 5000+: neither the training's (100000+) nor the evaluation's (10-209).
TEST(PersonDetector, FindsMostRenderedPeopleWhereTheyStand)
{
  const World corridor = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  const PersonModel model = loadPersonModel(kModel);
  int found = 0, false_detections = 0;
  for (std::uint64_t seed = 5000; seed < 5012; ++seed) {
    const Detected d = detectIn(makePeopleSample(corridor, seed, PeopleSampleKind::kPersonAlone),
                                static_cast<std::uint32_t>(seed), model);
    found += d.found;
    false_detections += d.false_detections;
    if (d.found) {
      EXPECT_LT(d.error_m, 0.3) << "seed " << seed;
    }
  }
  // The evaluation measures 0.86 recall over 80 people; 12 here leave room for its spread.
  EXPECT_GE(found, 8);
  EXPECT_LE(false_detections, 1);
}

namespace
{

/// @p s with the robot moved along its line of sight to @p range_m from the person: nearer
/// than the level camera sees their head.
PerceptionSample nearer(PerceptionSample s, double range_m)
{
  const double bearing = std::atan2(s.true_y_m - s.robot_y_m, s.true_x_m - s.robot_x_m);
  s.robot_x_m = s.true_x_m - range_m * std::cos(bearing);
  s.robot_y_m = s.true_y_m - range_m * std::sin(bearing);
  s.optical = leftOpticalInMap(s.robot_x_m, s.robot_y_m, s.robot_yaw_rad);
  return s;
}

}  // namespace

TEST(PersonDetector, FindsNearPeopleWhoseHeadTheImageCutsByDepthAndSize)
{
  const World corridor = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  const PersonModel model = loadPersonModel(kModel);
  int found = 0, found_without = 0, false_detections = 0;
  for (std::uint64_t seed = 7000; seed < 7012; ++seed) {
    const PerceptionSample far = makePeopleSample(corridor, seed, PeopleSampleKind::kPersonAlone);
    const double range = 1.2 + 1.0 * static_cast<double>(seed % 4) / 3.0;  // 1.2 - 2.2 m
    const PerceptionSample s = nearer(far, range);
    const Detected d = detectIn(s, static_cast<std::uint32_t>(seed), model);
    found += d.found;
    false_detections += d.false_detections;
    if (d.found) {
      EXPECT_LT(d.error_m, 0.3) << "seed " << seed;
    }
    PersonDetectorParams without;
    without.head_cut_max_range_m = 0.0;
    found_without += detectIn(s, static_cast<std::uint32_t>(seed), model, without).found;
  }
  // 10 of the 12 when written.
  EXPECT_GE(found, 8);
  EXPECT_LE(false_detections, 2);
  // Without the near rule the head-shoulder test cannot take them.
  EXPECT_LE(found_without, 2);
}

TEST(PersonDetector, PlacesAPersonTheImagesSideCutsBeyondTheSeenPart)
{
  const World corridor = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  const PersonModel model = loadPersonModel(kModel);
  PersonDetectorParams seen_centre;
  seen_centre.side_cut_half_width_m = 1e-3;  // the middle of what is seen, as before the rule
  int both = 0, better = 0, worse = 0;
  for (std::uint64_t seed = 7100; seed < 7112; ++seed) {
    // 5.5 m away, the robot turned so that the person's centre is 19 degrees to the right of
    // the optical axis: the image's right edge (21.6 degrees) cuts their far shoulder off.
    // (Cut much more, and the head-shoulder test no longer takes them.)
    PerceptionSample s =
        nearer(makePeopleSample(corridor, seed, PeopleSampleKind::kPersonAlone), 5.5);
    const double bearing = std::atan2(s.true_y_m - s.robot_y_m, s.true_x_m - s.robot_x_m);
    s.robot_yaw_rad = bearing + 19.0 * M_PI / 180.0;
    s.optical = leftOpticalInMap(s.robot_x_m, s.robot_y_m, s.robot_yaw_rad);
    const Detected d = detectIn(s, static_cast<std::uint32_t>(seed), model);
    const Detected c = detectIn(s, static_cast<std::uint32_t>(seed), model, seen_centre);
    if (!d.found || !c.found) continue;
    ++both;
    EXPECT_LT(d.error_m, 0.2) << "seed " << seed;
    better += d.error_m < c.error_m - 0.01;
    worse += d.error_m > c.error_m + 0.01;
  }
  // When written: 11 found, 5 placed better by more than 1 cm, none worse.
  ASSERT_GE(both, 8);
  EXPECT_GE(better, 3);
  EXPECT_EQ(worse, 0);
}

TEST(PersonDetector, RarelyTakesADecoyForAPerson)
{
  const World corridor = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  const PersonModel model = loadPersonModel(kModel);
  int false_detections = 0;
  for (std::uint64_t seed = 6000; seed < 6012; ++seed) {
    false_detections += detectIn(makePeopleSample(corridor, seed, PeopleSampleKind::kDecoyAlone),
                                 static_cast<std::uint32_t>(seed), model)
                            .false_detections;
  }
  EXPECT_LE(false_detections, 2);
}

TEST(PerceptionScenes, AreDeterministicAndShowTheirSubject)
{
  const World corridor = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const PerceptionSample a = makePeopleSample(corridor, seed, PeopleSampleKind::kPersonWithDecoy);
    const PerceptionSample b = makePeopleSample(corridor, seed, PeopleSampleKind::kPersonWithDecoy);
    EXPECT_EQ(a.true_x_m, b.true_x_m);
    EXPECT_TRUE(a.optical.isApprox(b.optical));
    ASSERT_EQ(a.world.people.size(), 1u);
    ASSERT_EQ(a.world.decoys.size(), 1u);
    const double range = std::hypot(a.true_x_m - a.robot_x_m, a.true_y_m - a.robot_y_m);
    EXPECT_GE(range, 2.5);
    EXPECT_LE(range, 4.6);
    // The person is in front of the camera (optical z > 0) and the region is around them.
    const Eigen::Vector3d in_camera =
        a.optical.inverse() * Eigen::Vector3d(a.true_x_m, a.true_y_m, 1.0);
    EXPECT_GT(in_camera.z(), 2.0);
    EXPECT_LT((a.posterior_mean - Eigen::Vector2d(a.true_x_m, a.true_y_m)).norm(), 1.0);
    const PerceptionSample alone = makePeopleSample(corridor, seed, PeopleSampleKind::kDecoyAlone);
    EXPECT_TRUE(alone.world.people.empty());
    EXPECT_TRUE(alone.subject_id.empty());
  }
  EXPECT_EQ(peopleSampleKind(0), PeopleSampleKind::kPersonAlone);
  EXPECT_EQ(peopleSampleKind(3), PeopleSampleKind::kPersonWithDecoy);
  EXPECT_EQ(peopleSampleKind(9), PeopleSampleKind::kDecoyAlone);
}
