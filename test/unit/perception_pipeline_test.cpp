// The whole per-frame perception on rendered stereo pairs of the corridor (the renderer is the
// truth): a chair found within 0.1 m from a posterior 0.15 m off, its r_err below the
// posterior's; a person found with the shipped person model, and counted but not processed
// without one; regions behind the camera, too large posteriors and views without depth give
// no detection and say why.
#include "rfid_stereo_nav/core/perception/perception_pipeline.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/perception/roi_depth.h"
#include "rfid_stereo_nav/core/perception/search_region.h"
#include "rfid_stereo_nav/core/sim/camera_mount.h"
#include "rfid_stereo_nav/core/sim/perception_scenes.h"
#include "rfid_stereo_nav/core/sim/scene.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

struct View
{
  World world;
  WorldObstacle chair;
  StereoInput input;
};

/// The red chair seen from 2 m, the camera 1 m up, tilted 10 deg down, turned @p pan_rad to
/// the left of the corridor's direction.
View viewRedChair(double yaw_rad, double pan_rad = 0.0)
{
  View v;
  v.world = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  v.world.people.clear();
  for (WorldObstacle& o : v.world.obstacles) {
    if (o.id == "red_chair") {
      o.yaw_rad = yaw_rad;
      v.chair = o;
    }
  }
  Eigen::Isometry3d optical = Eigen::Isometry3d::Identity();
  optical.translation() = Eigen::Vector3d(v.chair.x_m - 2.0, v.chair.y_m - 0.2, 1.0);
  Eigen::Matrix3d look;
  look << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  optical.linear() = Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                     Eigen::AngleAxisd(0.17, Eigen::Vector3d::UnitY()).toRotationMatrix() * look;
  const StereoCameraModel cam;
  StereoRenderer renderer(cam, RenderOptions{});
  StereoFrame frame;
  renderer.render(buildScene(v.world, 0.0), optical, frame);
  v.input.left_bgr = frame.left;
  v.input.right_bgr = frame.right;
  v.input.camera = PinholeCamera{cam.fx(), cam.fy(), cam.cx(), cam.cy()};
  v.input.baseline_m = cam.baseline_m;
  v.input.optical_in_map = optical;
  return v;
}

/// A tag tracked with a posterior off by (@p dx, @p dy) with a 0.2 m standard deviation.
TrackedTag trackedTag(const std::string& id, const TagDescription& d, double x, double y)
{
  TrackedTag t;
  t.tag_id = id;
  t.description = d;
  t.posterior.mean_m = Eigen::Vector2d(x, y);
  t.posterior.cov_m2 = Eigen::Vector2d(0.04, 0.04).asDiagonal();
  return t;
}

}  // namespace

TEST(PerceptionPipeline, FindsTheChairAndShrinksItsUncertainty)
{
  const PerceptionPipeline pipeline{PerceptionParams{}};
  for (const double yaw : {0.4, 2.2}) {
    const View v = viewRedChair(yaw);
    const TrackedTag tag =
        trackedTag(v.chair.tag_id, v.chair.description, v.chair.x_m + 0.15, v.chair.y_m - 0.1);
    const PerceptionResult r = pipeline.process(v.input, {tag});
    ASSERT_EQ(r.tags.size(), 1u);
    ASSERT_EQ(r.obstacles.size(), 1u) << yaw << ": " << toString(r.tags[0].outcome);
    const ObstacleDetection& d = r.obstacles[0];
    EXPECT_EQ(d.tag_id, v.chair.tag_id);
    EXPECT_EQ(d.object_class, ObjectClass::kChair);
    EXPECT_LT(std::hypot(d.pose.x_m - v.chair.x_m, d.pose.y_m - v.chair.y_m), 0.1) << yaw;
    EXPECT_LT(std::hypot(d.fused.mean_m.x() - v.chair.x_m, d.fused.mean_m.y() - v.chair.y_m), 0.1)
        << yaw;
    EXPECT_LT(d.radius_err_m, d.posterior_radius_err_m) << yaw;
    EXPECT_NEAR(d.posterior_radius_err_m, 0.4, 1e-9);
    EXPECT_LT(d.radius_err_m, 0.15) << yaw;
    EXPECT_DOUBLE_EQ(d.radius_m, v.chair.description.radius_m);
    EXPECT_NEAR(d.pose.range_m, 2.0, 0.5);
    // Stereo ran inside the region only, and the chosen blob lies in it.
    EXPECT_GT(r.stereo_roi.area(), 0);
    EXPECT_LT(r.stereo_roi.area(), 640 * 480);
    EXPECT_EQ(r.tags[0].outcome, TagOutcome::kDetected);
    EXPECT_EQ(r.tags[0].blob_bbox & r.tags[0].roi, r.tags[0].blob_bbox);
    EXPECT_GT(r.depth_fraction, 0.5);
  }
}

TEST(PerceptionPipeline, FindsAPersonNearTheirTagsPosterior)
{
  const PerceptionPipeline pipeline(
      PerceptionParams{},
      loadPersonModel(std::string(RSN_SOURCE_DIR) + "/launch/config/person_model.yaml"));
  const World corridor = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  const StereoCameraModel cam;
  int found = 0;
  for (std::uint64_t seed = 7000; seed < 7006; ++seed) {
    const PerceptionSample s = makePeopleSample(corridor, seed, PeopleSampleKind::kPersonAlone);
    StereoRenderer renderer(cam, RenderOptions{2.0, 0.05, static_cast<std::uint32_t>(seed)});
    StereoFrame frame;
    renderer.render(buildScene(s.world, 0.0), s.optical, frame);
    StereoInput input{frame.left, frame.right,
                      PinholeCamera{cam.fx(), cam.fy(), cam.cx(), cam.cy()}, cam.baseline_m,
                      s.optical};
    const PerceptionResult r = pipeline.process(
        input, {trackedTag(s.tag_id, s.description, s.posterior_mean.x(), s.posterior_mean.y())});
    EXPECT_TRUE(r.obstacles.empty());
    EXPECT_EQ(r.people_skipped, 0);
    if (r.people.empty()) {
      EXPECT_EQ(r.tags[0].outcome, TagOutcome::kNoPerson) << seed;
      continue;
    }
    ++found;
    const ObstacleDetection& p = r.people.front();
    EXPECT_EQ(p.object_class, ObjectClass::kPerson);
    EXPECT_LT(std::hypot(p.pose.x_m - s.true_x_m, p.pose.y_m - s.true_y_m), 0.3) << seed;
    EXPECT_LT(p.radius_err_m, p.posterior_radius_err_m) << seed;
    EXPECT_NEAR(p.height_m, s.description.height_m, 0.2) << seed;
    EXPECT_EQ(r.tags[0].outcome, TagOutcome::kDetected);
  }
  EXPECT_GE(found, 4);
}

TEST(PerceptionPipeline, FindsAWalkerInTheRegionAheadOnceForTwoPersonTagsReadAtOnce)
{
  const PerceptionPipeline pipeline(
      PerceptionParams{},
      loadPersonModel(std::string(RSN_SOURCE_DIR) + "/launch/config/person_model.yaml"));
  const World corridor = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  const StereoCameraModel cam;
  const SearchRegionParams region;
  int found = 0;
  for (std::uint64_t seed = 7100; seed < 7106; ++seed) {
    const PerceptionSample s = makePeopleSample(corridor, seed, PeopleSampleKind::kPersonAlone);
    StereoRenderer renderer(cam, RenderOptions{2.0, 0.05, static_cast<std::uint32_t>(seed)});
    StereoFrame frame;
    renderer.render(buildScene(s.world, 0.0), s.optical, frame);
    StereoInput input{frame.left, frame.right,
                      PinholeCamera{cam.fx(), cam.fy(), cam.cx(), cam.cy()}, cam.baseline_m,
                      s.optical};
    // Two person tags read: both searched for in the same 11 m^2 stretch ahead (beyond
    // max_region_area_m2, which is for posteriors).
    const TrackedTag a =
        searchAhead("a", s.description, s.robot_x_m, s.robot_y_m, s.robot_yaw_rad, region);
    const TrackedTag b =
        searchAhead("b", s.description, s.robot_x_m, s.robot_y_m, s.robot_yaw_rad, region);
    ASSERT_TRUE(a.search_region);
    ASSERT_GT(a.region_area_m2, PerceptionParams{}.max_region_area_m2);
    const PerceptionResult r = pipeline.process(input, {a, b});
    EXPECT_NE(r.tags[0].outcome, TagOutcome::kRegionTooLarge);
    ASSERT_LE(r.people.size(), 1u) << "one person, reported once";
    if (r.people.empty()) continue;
    ++found;
    EXPECT_EQ(r.people[0].tag_id, "a");
    EXPECT_EQ(r.tags[1].outcome, TagOutcome::kNoPerson);
    EXPECT_LT(std::hypot(r.people[0].pose.x_m - s.true_x_m, r.people[0].pose.y_m - s.true_y_m), 0.3)
        << seed;
  }
  EXPECT_GE(found, 4);
}

TEST(SearchRegion, IsTheRectangleAheadAndBadParametersAreErrors)
{
  SearchRegionParams p;
  p.near_m = 1.0;
  p.far_m = 5.0;
  p.half_width_m = 1.0;
  TagDescription d;
  const TrackedTag t = searchAhead("p", d, 2.0, 1.0, M_PI / 2, p);  // facing +y
  ASSERT_EQ(t.region_map.size(), 4u);
  for (const Eigen::Vector2d& c : t.region_map) {
    EXPECT_NEAR(std::abs(c.x() - 2.0), 1.0, 1e-9);
    EXPECT_TRUE(std::abs(c.y() - 2.0) < 1e-9 || std::abs(c.y() - 6.0) < 1e-9) << c.y();
  }
  EXPECT_NEAR(t.region_area_m2, 8.0, 1e-9);
  EXPECT_NEAR(t.posterior.mean_m.x(), 2.0, 1e-9);
  EXPECT_NEAR(t.posterior.mean_m.y(), 4.0, 1e-9);
  SearchRegionParams q;
  q.far_m = q.near_m;
  EXPECT_THROW(q.validate(), ConfigError);
  q = SearchRegionParams{};
  q.half_width_m = 0.0;
  EXPECT_THROW(q.validate(), ConfigError);
  q = SearchRegionParams{};
  q.recent_s = -1.0;
  EXPECT_THROW(q.validate(), ConfigError);
  EXPECT_NO_THROW(SearchRegionParams{}.validate());
}

// Where a frame surely looked for people: the search rectangle within the camera's view,
// sure_margin_m inside both; counter-clockwise, in the map frame.
TEST(SearchRegion, SurelySearchedIsTheRectangleWithinTheViewLessTheMargin)
{
  const SearchRegionParams p;  // 0.9-5.5 m ahead, 1.2 m to either side, margin 0.4 m
  const double half_view = 21.5 * M_PI / 180.0;
  const auto inside = [](const std::vector<Eigen::Vector2d>& poly, double x, double y) {
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % poly.size()];
      if ((b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x()) < 0.0) return false;
    }
    return true;
  };
  // Facing +x from the origin: the view's edge at x tan(21.5 deg), 0.43 m in at the margin.
  const std::vector<Eigen::Vector2d> ahead = surelySearched(BaseInMap{0.0, 0.0, 0.0}, half_view, p);
  ASSERT_GE(ahead.size(), 5u);
  EXPECT_TRUE(inside(ahead, 2.0, 0.0));
  EXPECT_TRUE(inside(ahead, 2.0, 0.3));
  EXPECT_FALSE(inside(ahead, 2.0, 0.4)) << "the view is 0.79 m wide there, 0.36 m at the margin";
  EXPECT_TRUE(inside(ahead, 4.5, -0.75));
  EXPECT_FALSE(inside(ahead, 4.5, -0.85)) << "the rectangle's side, less the margin";
  EXPECT_FALSE(inside(ahead, 1.2, 0.0)) << "nearer than near_m + the margin";
  EXPECT_FALSE(inside(ahead, 5.2, 0.0)) << "farther than far_m - the margin";
  EXPECT_FALSE(inside(ahead, -3.0, 0.0));
  // Facing +y from (2, 1): the same region turned.
  const std::vector<Eigen::Vector2d> up =
      surelySearched(BaseInMap{2.0, 1.0, M_PI / 2}, half_view, p);
  EXPECT_TRUE(inside(up, 2.0, 5.5));
  EXPECT_TRUE(inside(up, 2.75, 5.5));  // to the right of the heading, inside
  EXPECT_FALSE(inside(up, 2.0, 1.9));
  // Nothing left: a margin as wide as the view.
  SearchRegionParams wide = p;
  wide.sure_margin_m = 2.5;
  EXPECT_TRUE(surelySearched(BaseInMap{}, half_view, wide).empty());
  EXPECT_TRUE(surelySearched(BaseInMap{}, 0.0, p).empty());
  wide.sure_margin_m = -0.1;
  EXPECT_THROW(wide.validate(), ConfigError);

  // A frame's region: only when it searched ahead for a person; the half view from the
  // intrinsics (fx 811 px, cx 319.5 of 640: 21.5 deg).
  TagDescription person;
  person.kind = TagKind::kPerson;
  TagDescription chair;
  chair.kind = TagKind::kObstacle;
  TrackedTag at_posterior;
  at_posterior.description = person;  // looked for at their posterior: not a search ahead
  const std::vector<TrackedTag> no_search{at_posterior};
  EXPECT_TRUE(peopleSearched(no_search, BaseInMap{}, 811.0, 319.5, 640, p).empty());
  const std::vector<TrackedTag> search{searchAhead("p", person, 0.0, 0.0, 0.0, p),
                                       searchAhead("c", chair, 0.0, 0.0, 0.0, p)};
  const std::vector<Eigen::Vector2d> region =
      peopleSearched(search, BaseInMap{}, 811.0, 319.5, 640, p);
  const std::vector<Eigen::Vector2d> expected =
      surelySearched(BaseInMap{}, std::atan2(319.5, 811.0), p);
  ASSERT_EQ(region.size(), expected.size());
  for (std::size_t i = 0; i < region.size(); ++i)
    EXPECT_NEAR((region[i] - expected[i]).norm(), 0.0, 1e-12);
}

TEST(PerceptionPipeline, WithoutAPersonModelPeopleAreCountedAndLandmarksIgnored)
{
  const View v = viewRedChair(0.4);
  TagDescription person;
  person.kind = TagKind::kPerson;
  person.object_class = ObjectClass::kPerson;
  person.radius_m = 0.3;
  person.height_m = 1.7;
  TagDescription landmark;
  landmark.kind = TagKind::kLandmark;
  landmark.object_class = ObjectClass::kWallLandmark;
  const PerceptionResult r =
      PerceptionPipeline(PerceptionParams{})
          .process(v.input, {trackedTag("p", person, v.chair.x_m + 0.5, v.chair.y_m - 0.5),
                             trackedTag("l", landmark, v.chair.x_m, 1.2)});
  EXPECT_EQ(r.people_skipped, 1);
  EXPECT_EQ(r.tags[0].outcome, TagOutcome::kNoPersonModel);
  EXPECT_GT(r.tags[0].roi.area(), 0);
  EXPECT_EQ(r.tags[1].outcome, TagOutcome::kNotAnObstacle);
  EXPECT_TRUE(r.obstacles.empty());
  // No obstacle tag in view: no stereo at all.
  EXPECT_TRUE(r.disparity_px.empty());
  EXPECT_EQ(r.stereo_roi.area(), 0);
}

TEST(PerceptionPipeline, SaysWhyThereIsNoDetection)
{
  const View v = viewRedChair(0.4);
  const PerceptionPipeline pipeline{PerceptionParams{}};
  const TagDescription& d = v.chair.description;
  const Eigen::Vector3d cam = v.input.optical_in_map.translation();
  // Behind the camera.
  TrackedTag behind = trackedTag("behind", d, cam.x() - 2.0, cam.y());
  // A posterior still spread over the corridor.
  TrackedTag wide = trackedTag("wide", d, v.chair.x_m, v.chair.y_m);
  wide.posterior.cov_m2 = Eigen::Vector2d(1.0, 1.0).asDiagonal();
  // Non-finite.
  TrackedTag nan = trackedTag("nan", d, std::nan(""), 0.0);
  // In view but of a colour nothing has there (blue).
  TagDescription blue = d;
  blue.hue_min = 100;
  blue.hue_max = 125;
  TrackedTag no_blob = trackedTag("blue", blue, v.chair.x_m, v.chair.y_m);
  const PerceptionResult r = pipeline.process(v.input, {behind, wide, nan, no_blob});
  EXPECT_EQ(r.tags[0].outcome, TagOutcome::kRoiOffImage);
  EXPECT_TRUE(r.tags[0].roi.empty());
  EXPECT_EQ(r.tags[1].outcome, TagOutcome::kRegionTooLarge);
  EXPECT_EQ(r.tags[2].outcome, TagOutcome::kBadPosterior);
  EXPECT_EQ(r.tags[3].outcome, TagOutcome::kNoBlob);
  EXPECT_TRUE(r.obstacles.empty());
}

TEST(PerceptionPipeline, ABlackPairHasNoDepth)
{
  View v = viewRedChair(0.4);
  v.input.left_bgr.setTo(cv::Scalar::all(0));
  v.input.right_bgr.setTo(cv::Scalar::all(0));
  const PerceptionResult r =
      PerceptionPipeline(PerceptionParams{})
          .process(v.input,
                   {trackedTag(v.chair.tag_id, v.chair.description, v.chair.x_m, v.chair.y_m)});
  EXPECT_EQ(r.tags[0].outcome, TagOutcome::kNoDepth);
  EXPECT_LT(r.depth_fraction, 0.02);
  EXPECT_TRUE(r.obstacles.empty());
}

TEST(PerceptionPipeline, RejectsInputItCannotUse)
{
  const View v = viewRedChair(0.4);
  const PerceptionPipeline pipeline{PerceptionParams{}};
  StereoInput bad = v.input;
  bad.right_bgr = cv::Mat(240, 320, CV_8UC3);
  EXPECT_THROW(pipeline.process(bad, {}), std::invalid_argument);
  bad = v.input;
  bad.camera.fx = 0.0;
  EXPECT_THROW(pipeline.process(bad, {}), std::invalid_argument);
  bad = v.input;
  bad.baseline_m = 0.0;
  EXPECT_THROW(pipeline.process(bad, {}), std::invalid_argument);
  PerceptionParams p;
  p.max_num_disparities = 100;
  EXPECT_THROW(PerceptionPipeline{p}, ConfigError);
}

TEST(PerceptionPipeline, HalfResolutionStereoStillFindsChairsFromTheRobotsCamera)
{
  PerceptionParams params;
  params.obstacle_downscale = 2;
  const PerceptionPipeline pipeline{params};
  const World corridor = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  const StereoCameraModel cam;
  int found = 0;
  for (std::uint64_t seed = 300; seed < 306; ++seed) {
    const PerceptionSample s = makeChairSample(corridor, seed);
    StereoRenderer renderer(cam, RenderOptions{2.0, 0.05, static_cast<std::uint32_t>(seed)});
    StereoFrame frame;
    renderer.render(buildScene(s.world, 0.0), s.optical, frame);
    const StereoInput input{frame.left, frame.right,
                            PinholeCamera{cam.fx(), cam.fy(), cam.cx(), cam.cy()}, cam.baseline_m,
                            s.optical};
    TrackedTag tag =
        trackedTag(s.tag_id, s.description, s.posterior_mean.x(), s.posterior_mean.y());
    tag.region_map = s.region;
    const PerceptionResult r = pipeline.process(input, {tag});
    // Depth only inside the region, at full size.
    EXPECT_EQ(r.depth_m.size(), frame.left.size());
    if (r.obstacles.empty()) continue;
    ++found;
    EXPECT_LT(
        std::hypot(r.obstacles[0].pose.x_m - s.true_x_m, r.obstacles[0].pose.y_m - s.true_y_m), 0.2)
        << seed;
  }
  // Coarser than full resolution (the default): most, not all, of these six scenes give a
  // chair within 0.2 m.
  EXPECT_GE(found, 4);
}

TEST(PerceptionPipeline, AnObjectFarFromItsTagsPosteriorIsSomethingElse)
{
  const View v = viewRedChair(0.4);
  // The posterior 1.5 m beyond the chair (sigma 0.2 m: the gate is 0.5 + 0.4 m), its region
  // drawn around the chair, so that the chair is in view but not where the tag says.
  TrackedTag tag = trackedTag(v.chair.tag_id, v.chair.description, v.chair.x_m + 1.5, v.chair.y_m);
  for (const double sx : {-0.3, 0.3}) {
    for (const double sy : {-0.3, 0.3})
      tag.region_map.push_back(Eigen::Vector2d(v.chair.x_m + sx, v.chair.y_m + sy));
  }
  const PerceptionResult far = PerceptionPipeline(PerceptionParams{}).process(v.input, {tag});
  EXPECT_TRUE(far.obstacles.empty());
  EXPECT_EQ(far.tags[0].outcome, TagOutcome::kOutsidePosterior);
  // The same with the posterior on the chair: found.
  tag.posterior.mean_m = Eigen::Vector2d(v.chair.x_m + 0.1, v.chair.y_m);
  const PerceptionResult near = PerceptionPipeline(PerceptionParams{}).process(v.input, {tag});
  EXPECT_EQ(near.obstacles.size(), 1u) << toString(near.tags[0].outcome);
}

TEST(PerceptionPipeline, AChairCutByTheImagesSideIsNotPlaced)
{
  // A chair half out of view is not placed from its visible part (a fit to that part puts it
  // far from where it stands): kCutByImageSide. Turned 22 deg left, the red chair reaches past
  // the image's right side (its centre 16 deg right of the axis, the view 21.5 deg); turned
  // 15 deg, all of it is in view and it is found. (Turned 26 deg or more, what is left in view
  // is too small for a chair: no blob.)
  const TagDescription& d = viewRedChair(0.4).chair.description;
  for (const double pan_deg : {15.0, 22.0}) {
    const View v = viewRedChair(0.4, pan_deg * M_PI / 180.0);
    const TrackedTag tag = trackedTag(v.chair.tag_id, d, v.chair.x_m + 0.15, v.chair.y_m - 0.1);
    const PerceptionResult r = PerceptionPipeline(PerceptionParams{}).process(v.input, {tag});
    ASSERT_EQ(r.tags.size(), 1u);
    if (pan_deg < 20.0) {
      EXPECT_EQ(r.obstacles.size(), 1u) << toString(r.tags[0].outcome);
    } else {
      EXPECT_TRUE(r.obstacles.empty());
      EXPECT_EQ(r.tags[0].outcome, TagOutcome::kCutByImageSide) << toString(r.tags[0].outcome);
    }
  }
}

TEST(PerceptionPipeline, DisparitiesBeyondTheImagesWidthGiveNoDepthNotAThrow)
{
  // Something 0.17 m from the camera: disparities of about 570 px, which a 640 px image (or
  // its half) cannot search with the search range above them. No depth there, no exception.
  const World world = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  StereoCameraModel cam;
  StereoRenderer renderer(cam, RenderOptions{});
  StereoFrame frame;
  renderer.render(buildScene(world, 0.0), leftOpticalInMap(5.0, 0.0, 0.0), frame);
  const PinholeCamera pinhole{cam.fx(), cam.fy(), cam.cx(), cam.cy()};
  for (const int downscale : {1, 2}) {
    RoiDepth d;
    ASSERT_NO_THROW(d = depthInRoi(frame.left, frame.right, cv::Rect(200, 100, 240, 200), pinhole,
                                   cam.baseline_m, DisparityRange{560, 128}, StereoMatcherParams{},
                                   downscale))
        << downscale;
    EXPECT_EQ(cv::countNonZero(d.depth_m == d.depth_m), 0) << downscale;  // all NaN
    // A search that fits still gives depth.
    d = depthInRoi(frame.left, frame.right, cv::Rect(200, 100, 240, 200), pinhole, cam.baseline_m,
                   DisparityRange{0, 64}, StereoMatcherParams{}, downscale);
    EXPECT_GT(cv::countNonZero(d.depth_m == d.depth_m), 1000) << downscale;
  }
}

TEST(SearchRegion, ObstaclesAtTheirPosteriorPeopleReadLatelyAheadAndNothingElse)
{
  SearchRegionParams p;
  p.recent_s = 10.0;
  const auto known = [](const std::string& id, TagKind kind, double since_read_s) {
    KnownTag k;
    k.tag_id = id;
    k.description.kind = kind;
    k.posterior.mean_m = Eigen::Vector2d(3.0, -0.5);
    k.posterior.cov_m2 = 0.04 * Eigen::Matrix2d::Identity();
    k.area90_m2 = 0.75;
    k.since_read_s = since_read_s;
    return k;
  };
  const std::vector<KnownTag> tags{
      known("chair", TagKind::kObstacle, 30.0), known("walker", TagKind::kPerson, 2.0),
      known("gone", TagKind::kPerson, 12.0), known("landmark", TagKind::kLandmark, 0.0)};
  const BaseInMap base{1.0, 0.0, 0.0};
  std::vector<TrackedTag> t = tagsToLookFor(tags, base, p);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].tag_id, "chair");
  EXPECT_FALSE(t[0].search_region);
  EXPECT_NEAR(t[0].posterior.mean_m.y(), -0.5, 1e-12);
  EXPECT_NEAR(t[0].region_area_m2, 0.75, 1e-12);
  EXPECT_EQ(t[1].tag_id, "walker");
  EXPECT_TRUE(t[1].search_region);
  EXPECT_NEAR(t[1].posterior.mean_m.x(), 1.0 + 0.5 * (p.near_m + p.far_m), 1e-9);
  // Without the robot's pose a walker is looked for where their posterior says.
  t = tagsToLookFor(tags, std::nullopt, p);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_FALSE(t[1].search_region);
  EXPECT_NEAR(t[1].posterior.mean_m.x(), 3.0, 1e-12);
}
