// The stereo matcher on rendered pairs of the simulated corridor (truth: fx * B / Z from the
// renderer's depth, an independent model): accuracy, the ROI computed alone equal to the full
// frame inside the ROI, PFM files, scoring, and bad input.
#include "rfid_stereo_nav/core/perception/stereo_matcher.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/perception/disparity_io.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

struct Pair
{
  cv::Mat left, right, truth;
};

/// The corridor seen from x = @p x_m along +x, and the true disparity of every pixel.
Pair renderPair(double x_m)
{
  static const World world = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  const StereoCameraModel camera;
  StereoRenderer renderer(camera, RenderOptions{});
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x_m, 0.06, 1.0);
  // Optical frame: z along +x of the map, x along -y, y along -z.
  Eigen::Matrix3d r;
  r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  pose.linear() = r;
  StereoFrame frame;
  renderer.render(buildScene(world, 0.0), pose, frame);
  Pair p{frame.left, frame.right, cv::Mat(frame.depth.size(), CV_32FC1)};
  for (int y = 0; y < p.truth.rows; ++y) {
    for (int x = 0; x < p.truth.cols; ++x) {
      const float z = frame.depth.at<float>(y, x);
      p.truth.at<float>(y, x) = std::isfinite(z) && z > 0.0f
                                    ? static_cast<float>(camera.fx() * camera.baseline_m / z)
                                    : std::numeric_limits<float>::infinity();
    }
  }
  return p;
}

/// Both maps equal pixel by pixel inside @p roi (NaN counts as equal to NaN).
int differingPixels(const cv::Mat& a, const cv::Mat& b, const cv::Rect& roi)
{
  int n = 0;
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    for (int x = roi.x; x < roi.x + roi.width; ++x) {
      const float u = a.at<float>(y, x), v = b.at<float>(y, x);
      if (!(u == v || (std::isnan(u) && std::isnan(v)))) ++n;
    }
  }
  return n;
}

}  // namespace

TEST(StereoMatcher, MatchesTheRenderedCorridorToTheBaselinesDisparity)
{
  const Pair p = renderPair(3.0);
  StereoMatcherParams params;
  params.num_disparities = 64;
  const StereoMatcher matcher(params);
  const DisparityScore s = scoreDisparity(matcher.compute(p.left, p.right), p.truth, 2.0, 64);
  ASSERT_GT(s.evaluable, 100000);
  EXPECT_LT(s.bad_fraction, 0.10);
  EXPECT_LT(s.median_error_px, 0.5);
  EXPECT_GT(s.density, 0.95);
}

TEST(StereoMatcher, TheRoiAloneEqualsTheFullFrameInsideIt)
{
  const Pair p = renderPair(4.0);
  for (const auto algorithm :
       {StereoMatcherParams::Algorithm::kSgbm, StereoMatcherParams::Algorithm::kBm}) {
    StereoMatcherParams params;
    params.algorithm = algorithm;
    params.block_size = algorithm == StereoMatcherParams::Algorithm::kBm ? 9 : 3;
    const StereoMatcher matcher(params);
    const cv::Mat full = matcher.compute(p.left, p.right);
    const bool bm = algorithm == StereoMatcherParams::Algorithm::kBm;
    std::vector<cv::Rect> rois{cv::Rect(250, 150, 120, 90), cv::Rect(0, 0, 80, 60)};
    // OpenCV's BM works in stripes of rows whose split depends on the image's height, which
    // changes the last rows' subpixel values by 1/16 px: BM is exact away from the bottom.
    if (!bm) rois.push_back(cv::Rect(560, 400, 200, 200));
    for (const cv::Rect& roi : rois) {
      const cv::Mat part = matcher.computeInRoi(p.left, p.right, roi);
      const cv::Rect inside = roi & cv::Rect(0, 0, full.cols, full.rows);
      EXPECT_EQ(differingPixels(full, part, inside), 0) << (bm ? "bm " : "sgbm ") << roi;
      // Nothing outside the region.
      EXPECT_TRUE(std::isnan(
          part.at<float>(inside.y + inside.height - 1 == full.rows - 1 ? 0 : full.rows - 1, 0)));
      // And it used less than the whole frame, except where the region needs all of it.
      EXPECT_LE(matcher.supportOf(roi, full.size()).area(), full.cols * full.rows);
    }
    // Off the image or empty: nothing computed.
    const cv::Mat none = matcher.computeInRoi(p.left, p.right, cv::Rect(700, 500, 30, 30));
    EXPECT_EQ(cv::countNonZero(none == none), 0);
  }
}

TEST(StereoMatcher, BlockMatchingNeedsOnlyTheRoisBand)
{
  StereoMatcherParams params;
  params.algorithm = StereoMatcherParams::Algorithm::kBm;
  params.block_size = 9;
  const StereoMatcher matcher(params);
  const cv::Rect support = matcher.supportOf(cv::Rect(300, 200, 100, 50), cv::Size(640, 480));
  EXPECT_LT(support.area(), 640 * 480 / 4);
  EXPECT_LE(support.x, 300 - params.num_disparities);
}

TEST(StereoMatcher, PostFilteringBeatsPlainSgbm)
{
  const Pair p = renderPair(2.0);
  StereoMatcherParams plain;
  plain.uniqueness_ratio = 10;
  plain.fill_holes_max_px = 0;
  plain.median_px = 0;
  const StereoMatcherParams filtered;
  const double bad_plain =
      scoreDisparity(StereoMatcher(plain).compute(p.left, p.right), p.truth, 2.0, 64).bad_fraction;
  const double bad_filtered =
      scoreDisparity(StereoMatcher(filtered).compute(p.left, p.right), p.truth, 2.0, 64)
          .bad_fraction;
  EXPECT_LT(bad_filtered, bad_plain);
}

TEST(DisparityIo, PfmRoundTripsIncludingNonFiniteValues)
{
  cv::Mat m(3, 4, CV_32FC1);
  for (int i = 0; i < 12; ++i) m.at<float>(i / 4, i % 4) = 0.5f * static_cast<float>(i) - 1.0f;
  m.at<float>(1, 2) = std::numeric_limits<float>::quiet_NaN();
  m.at<float>(2, 3) = std::numeric_limits<float>::infinity();
  const std::string path = testing::TempDir() + "/m.pfm";
  writePfm(path, m);
  const cv::Mat back = readPfm(path);
  ASSERT_EQ(back.size(), m.size());
  EXPECT_EQ(back.at<float>(0, 0), -1.0f);  // the top row stays on top
  EXPECT_EQ(back.at<float>(2, 2), m.at<float>(2, 2));
  EXPECT_TRUE(std::isnan(back.at<float>(1, 2)));
  EXPECT_TRUE(std::isinf(back.at<float>(2, 3)));
  EXPECT_THROW(readPfm(testing::TempDir() + "/missing.pfm"), std::runtime_error);
}

TEST(DisparityIo, ScoreCountsMissingEstimatesAsBad)
{
  cv::Mat truth(1, 6, CV_32FC1, cv::Scalar(1.0f));
  truth.at<float>(0, 5) = std::numeric_limits<float>::infinity();  // not evaluable
  cv::Mat est = truth.clone();
  est.at<float>(0, 2) = std::numeric_limits<float>::quiet_NaN();  // missing: bad
  est.at<float>(0, 3) = 4.0f;                                     // off by 3: bad
  est.at<float>(0, 4) = 2.5f;                                     // off by 1.5: good
  // x = 0 is skipped (x - d < 0), and skip_left 1 drops x = 0 too: evaluable x = 1..4.
  const DisparityScore s = scoreDisparity(est, truth, 2.0, 1);
  EXPECT_EQ(s.evaluable, 4);
  EXPECT_DOUBLE_EQ(s.bad_fraction, 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(s.density, 3.0 / 4.0);
}

TEST(StereoMatcher, RejectsBadInput)
{
  const StereoMatcher matcher{StereoMatcherParams{}};
  const cv::Mat a(100, 200, CV_8UC3, cv::Scalar(0)), b(100, 201, CV_8UC3, cv::Scalar(0));
  EXPECT_THROW(matcher.compute(a, b), std::invalid_argument);
  EXPECT_THROW(matcher.compute(cv::Mat(100, 200, CV_32FC1), cv::Mat(100, 200, CV_32FC1)),
               std::invalid_argument);
  EXPECT_THROW(matcher.compute(cv::Mat(100, 60, CV_8UC3), cv::Mat(100, 60, CV_8UC3)),
               std::invalid_argument);
  StereoMatcherParams p;
  p.num_disparities = 50;
  EXPECT_THROW(StereoMatcher{p}, ConfigError);
  p = StereoMatcherParams{};
  p.block_size = 4;
  EXPECT_THROW(StereoMatcher{p}, ConfigError);
  EXPECT_THROW(stereoAlgorithmFromString("sad"), ConfigError);
}

TEST(StereoMatcher, DepthFromDisparityIsFocalTimesBaselineOverDisparity)
{
  cv::Mat d(1, 4, CV_32FC1);
  d.at<float>(0, 0) = 10.0f;
  d.at<float>(0, 1) = 20.0f;
  d.at<float>(0, 2) = std::numeric_limits<float>::quiet_NaN();
  d.at<float>(0, 3) = 0.0f;
  const cv::Mat z = depthFromDisparity(d, 500.0, 0.1);
  EXPECT_FLOAT_EQ(z.at<float>(0, 0), 5.0f);
  EXPECT_FLOAT_EQ(z.at<float>(0, 1), 2.5f);
  EXPECT_TRUE(std::isnan(z.at<float>(0, 2)));
  EXPECT_TRUE(std::isnan(z.at<float>(0, 3)));
  // Middlebury's doffs: Z = f B / (d + doffs).
  EXPECT_FLOAT_EQ(depthFromDisparity(d, 500.0, 0.1, 10.0).at<float>(0, 0), 2.5f);
}
