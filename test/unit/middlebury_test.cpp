// Real data: the Middlebury 2014 Motorcycle pair (quarter size) with its ground truth, fetched
// by scripts/fetch_middlebury (scripts/test runs it first). The post-filtered SGBM must keep
// bad-2.0 at or below 8 % (a pixel without an estimate counting as bad) and beat plain SGBM.
#include "rfid_stereo_nav/core/perception/disparity_io.h"
#include "rfid_stereo_nav/core/perception/stereo_matcher.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

using namespace rfid_stereo_nav::core;

namespace
{

const std::string kDir = RSN_MIDDLEBURY_DIR;

DisparityScore run(const StereoMatcherParams& p)
{
  const cv::Mat left = cv::imread(kDir + "/motorcycle_left.png", cv::IMREAD_COLOR);
  const cv::Mat right = cv::imread(kDir + "/motorcycle_right.png", cv::IMREAD_COLOR);
  EXPECT_FALSE(left.empty()) << "run scripts/fetch_middlebury: no " << kDir;
  const cv::Mat truth = readPfm(kDir + "/motorcycle_disp.pfm");
  return scoreDisparity(StereoMatcher(p).compute(left, right), truth, 2.0,
                        p.min_disparity + p.num_disparities);
}

}  // namespace

TEST(Middlebury, PostFilteredSgbmKeepsBad2At8PercentAndBeatsPlainSgbm)
{
  StereoMatcherParams ours;
  ours.num_disparities = 64;
  StereoMatcherParams plain = ours;
  plain.uniqueness_ratio = 10;
  plain.fill_holes_max_px = 0;
  plain.median_px = 0;
  const DisparityScore a = run(ours), b = run(plain);
  ASSERT_GT(a.evaluable, 250000);
  EXPECT_LE(a.bad_fraction, 0.08);
  EXPECT_LT(a.bad_fraction, b.bad_fraction);
  EXPECT_LT(a.median_error_px, 0.5);
}
