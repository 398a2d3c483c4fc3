// stereo_depth: disparity (and depth) of a rectified stereo pair, as the perception pipeline
// computes it (core::StereoMatcher).
//
//   stereo_depth --left L.png --right R.png --min-disparity D0 --num-disparities N --out disp.pfm
//                [--algorithm sgbm|bm] [--block-size B] [--fill-holes PX] [--median 0|3|5]
//                [--p1 P --p2 P (per pixel of the window)] [--uniqueness PCT] [--lr-diff PX]
//                [--roi X,Y,W,H]
//                [--focal-px F --baseline-m B [--doffs-px D] [--depth-out depth.pfm]]
//                [--truth gt.pfm]
//
// Defaults: core::StereoMatcherParams (post-filtered SGBM). Plain SGBM: --uniqueness 10
// --fill-holes 0 --median 0.
// disp.pfm: float disparity [px], non-finite where there is no estimate. With the calibration,
// also depth [m] = F * B / (d + D) (default depth-out: disp_depth.pfm beside --out). Prints the
// matching time; with --truth, as its last line a JSON object with bad2 (the fraction of
// evaluable pixels off by more than 2 px, a pixel without an estimate counting as bad),
// density and median_err_px.

#include "cli_number.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/perception/disparity_io.h"
#include "rfid_stereo_nav/core/perception/stereo_matcher.h"

#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

using namespace rfid_stereo_nav::core;

namespace
{

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "stereo_depth: " << why
            << "\nusage: stereo_depth --left L --right R --min-disparity D0 --num-disparities N"
               " --out disp.pfm [--algorithm sgbm|bm] [--block-size B] [--fill-holes PX]"
               " [--roi X,Y,W,H] [--focal-px F --baseline-m B [--doffs-px D]"
               " [--depth-out depth.pfm]] [--truth gt.pfm]\n";
  std::exit(2);
}

double number(const std::string& flag, const std::string& value)
{
  return rfid_stereo_nav::tools::cliNumber(flag, value, usage);
}

}  // namespace

int main(int argc, char** argv)
{
  std::string left_path, right_path, out, depth_out, truth_path, roi_text;
  StereoMatcherParams p;
  double focal = 0.0, baseline = 0.0, doffs = 0.0;
  bool have_min = false, have_num = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--left")
      left_path = v;
    else if (a == "--right")
      right_path = v;
    else if (a == "--out")
      out = v;
    else if (a == "--depth-out")
      depth_out = v;
    else if (a == "--truth")
      truth_path = v;
    else if (a == "--roi")
      roi_text = v;
    else if (a == "--min-disparity")
      p.min_disparity = static_cast<int>(number(a, v)), have_min = true;
    else if (a == "--num-disparities")
      p.num_disparities = static_cast<int>(number(a, v)), have_num = true;
    else if (a == "--block-size")
      p.block_size = static_cast<int>(number(a, v));
    else if (a == "--fill-holes")
      p.fill_holes_max_px = static_cast<int>(number(a, v));
    else if (a == "--p1")
      p.p1_per_pixel = static_cast<int>(number(a, v));
    else if (a == "--p2")
      p.p2_per_pixel = static_cast<int>(number(a, v));
    else if (a == "--uniqueness")
      p.uniqueness_ratio = static_cast<int>(number(a, v));
    else if (a == "--lr-diff")
      p.max_left_right_diff_px = static_cast<int>(number(a, v));
    else if (a == "--median")
      p.median_px = static_cast<int>(number(a, v));
    else if (a == "--focal-px")
      focal = number(a, v);
    else if (a == "--baseline-m")
      baseline = number(a, v);
    else if (a == "--doffs-px")
      doffs = number(a, v);
    else if (a == "--algorithm") {
      try {
        p.algorithm = stereoAlgorithmFromString(v);
      } catch (const ConfigError& e) {
        usage(e.what());
      }
    } else
      usage("unknown argument " + a);
  }
  if (left_path.empty() || right_path.empty() || out.empty() || !have_min || !have_num)
    usage("--left, --right, --min-disparity, --num-disparities and --out are required");
  if ((focal > 0.0) != (baseline > 0.0)) usage("--focal-px and --baseline-m go together");

  const cv::Mat left = cv::imread(left_path, cv::IMREAD_COLOR);
  const cv::Mat right = cv::imread(right_path, cv::IMREAD_COLOR);
  if (left.empty()) usage("cannot read " + left_path);
  if (right.empty()) usage("cannot read " + right_path);
  try {
    const StereoMatcher matcher(p);
    const auto start = std::chrono::steady_clock::now();
    cv::Mat disparity;
    if (roi_text.empty()) {
      disparity = matcher.compute(left, right);
    } else {
      cv::Rect roi;
      char c1 = 0, c2 = 0, c3 = 0;
      std::istringstream in(roi_text);
      if (!(in >> roi.x >> c1 >> roi.y >> c2 >> roi.width >> c3 >> roi.height) || c1 != ',' ||
          c2 != ',' || c3 != ',')
        usage("--roi needs X,Y,W,H");
      disparity = matcher.computeInRoi(left, right, roi);
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("stereo_depth: %d x %d, disparities %d..%d, %.1f ms\n", left.cols, left.rows,
                p.min_disparity, p.min_disparity + p.num_disparities - 1, ms);
    writePfm(out, disparity);
    if (focal > 0.0) {
      const cv::Mat depth = depthFromDisparity(disparity, focal, baseline, doffs);
      if (depth_out.empty()) {
        const auto dot = out.rfind('.');
        depth_out = (dot == std::string::npos ? out : out.substr(0, dot)) + "_depth.pfm";
      }
      writePfm(depth_out, depth);
    }
    if (!truth_path.empty()) {
      const cv::Mat truth = readPfm(truth_path);
      const DisparityScore s =
          scoreDisparity(disparity, truth, 2.0, p.min_disparity + p.num_disparities);
      std::printf(
          "{\"bad2\": %.4f, \"density\": %.4f, \"median_err_px\": %.3f, \"evaluable\": %d,"
          " \"ms\": %.1f}\n",
          s.bad_fraction, s.density, s.median_error_px, s.evaluable, ms);
    }
  } catch (const std::exception& e) {
    std::cerr << "stereo_depth: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
