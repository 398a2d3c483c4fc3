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

struct Options
{
  std::string left_path, right_path, out_path;
  std::string depth_out_path;  ///< empty: <out without extension>_depth.pfm
  std::string truth_path;      ///< empty: no score
  std::string roi_text;        ///< X,Y,W,H; empty: the whole image
  StereoMatcherParams matcher;
  /// Calibration for the depth image; focal_px 0: no depth.
  double focal_px = 0.0, baseline_m = 0.0, doffs_px = 0.0;
};

/// The options of the command line; a bad argument exits through usage().
Options parseArgs(int argc, char** argv)
{
  Options o;
  StereoMatcherParams& p = o.matcher;
  bool have_min = false, have_num = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--left")
      o.left_path = v;
    else if (a == "--right")
      o.right_path = v;
    else if (a == "--out")
      o.out_path = v;
    else if (a == "--depth-out")
      o.depth_out_path = v;
    else if (a == "--truth")
      o.truth_path = v;
    else if (a == "--roi")
      o.roi_text = v;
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
      o.focal_px = number(a, v);
    else if (a == "--baseline-m")
      o.baseline_m = number(a, v);
    else if (a == "--doffs-px")
      o.doffs_px = number(a, v);
    else if (a == "--algorithm") {
      try {
        p.algorithm = stereoAlgorithmFromString(v);
      } catch (const ConfigError& e) {
        usage(e.what());
      }
    } else
      usage("unknown argument " + a);
  }
  if (o.left_path.empty() || o.right_path.empty() || o.out_path.empty() || !have_min || !have_num)
    usage("--left, --right, --min-disparity, --num-disparities and --out are required");
  if ((o.focal_px > 0.0) != (o.baseline_m > 0.0)) usage("--focal-px and --baseline-m go together");
  return o;
}

struct StereoPair
{
  cv::Mat left, right;  ///< BGR
};

/// The two images of --left and --right; one that cannot be read exits through usage().
StereoPair readPair(const Options& o)
{
  StereoPair pair{cv::imread(o.left_path, cv::IMREAD_COLOR),
                  cv::imread(o.right_path, cv::IMREAD_COLOR)};
  if (pair.left.empty()) usage("cannot read " + o.left_path);
  if (pair.right.empty()) usage("cannot read " + o.right_path);
  return pair;
}

/// The rectangle of --roi; text that is not X,Y,W,H exits through usage().
cv::Rect roiFromText(const std::string& text)
{
  cv::Rect roi;
  char c1 = 0, c2 = 0, c3 = 0;
  std::istringstream in(text);
  if (!(in >> roi.x >> c1 >> roi.y >> c2 >> roi.width >> c3 >> roi.height) || c1 != ',' ||
      c2 != ',' || c3 != ',')
    usage("--roi needs X,Y,W,H");
  return roi;
}

struct Result
{
  cv::Size image_size;
  cv::Mat disparity;  ///< CV_32FC1 [px], non-finite without an estimate
  double ms = 0.0;    ///< matching time [ms]
};

/// Matches @p pair. Throws for matcher parameters that make no matcher; a bad --roi exits
/// through usage() (it is read after the matcher is made, so a bad matcher is reported first).
Result run(const Options& o, const StereoPair& pair)
{
  const StereoMatcher matcher(o.matcher);
  const auto start = std::chrono::steady_clock::now();
  Result r;
  r.image_size = pair.left.size();
  if (o.roi_text.empty()) {
    r.disparity = matcher.compute(pair.left, pair.right);
  } else {
    r.disparity = matcher.computeInRoi(pair.left, pair.right, roiFromText(o.roi_text));
  }
  r.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

/// Prints the timing line, writes the disparity (and the depth), then scores against --truth.
/// The files are written before the truth is read, so an unreadable truth still leaves them.
/// Throws when a file cannot be written or read.
void report(const Result& r, const Options& o)
{
  const StereoMatcherParams& p = o.matcher;
  std::printf("stereo_depth: %d x %d, disparities %d..%d, %.1f ms\n", r.image_size.width,
              r.image_size.height, p.min_disparity, p.min_disparity + p.num_disparities - 1, r.ms);
  writePfm(o.out_path, r.disparity);
  if (o.focal_px > 0.0) {
    const cv::Mat depth = depthFromDisparity(r.disparity, o.focal_px, o.baseline_m, o.doffs_px);
    std::string depth_out = o.depth_out_path;
    if (depth_out.empty()) {
      const auto dot = o.out_path.rfind('.');
      depth_out =
          (dot == std::string::npos ? o.out_path : o.out_path.substr(0, dot)) + "_depth.pfm";
    }
    writePfm(depth_out, depth);
  }
  if (!o.truth_path.empty()) {
    const cv::Mat truth = readPfm(o.truth_path);
    const DisparityScore s =
        scoreDisparity(r.disparity, truth, 2.0, p.min_disparity + p.num_disparities);
    std::printf(
        "{\"bad2\": %.4f, \"density\": %.4f, \"median_err_px\": %.3f, \"evaluable\": %d,"
        " \"ms\": %.1f}\n",
        s.bad_fraction, s.density, s.median_error_px, s.evaluable, r.ms);
  }
}

}  // namespace

int main(int argc, char** argv)
{
  const Options options = parseArgs(argc, argv);
  const StereoPair pair = readPair(options);
  try {
    report(run(options, pair), options);
  } catch (const std::exception& e) {
    std::cerr << "stereo_depth: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
