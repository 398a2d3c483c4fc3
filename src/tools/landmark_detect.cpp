// landmark_detect: printed fiducial markers in a rectified image (core::detectMarkers), as
// the perception looks for the markers beside the landmark tags.
//
//   landmark_detect --image I --fx F --fy F --cx C --cy C [--marker-size-m S]
//                   [--dictionary apriltag_36h11] [--right R --baseline-m B] [--ids 11,12,...]
//
// --marker-size-m: side of the black square [m] (default 0.12: 8 of the 10 cells of the
// project's 15 cm print). --right: the right image of the rectified pair, for stereo ranges.
// --ids: report only these markers. Prints one line per marker, then as its last line a JSON
// array: [{"id", "corners_px": [[u, v] x 4], "bearing_rad", "elevation_rad",
// "position_m": [x, y, z], "orientation_xyzw": [x, y, z, w], "stereo_range_m" (with --right,
// null when the marker was not ranged)}], poses in the left optical frame (x right, y down,
// z forward). Exit codes: 0 ok, 1 unreadable image or detection error, 2 bad arguments.

#include "cli_number.h"
#include "rfid_stereo_nav/core/common/json.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/perception/landmark_detector.h"

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "landmark_detect: " << why
            << "\nusage: landmark_detect --image I --fx F --fy F --cx C --cy C"
               " [--marker-size-m S] [--dictionary apriltag_36h11] [--right R --baseline-m B]"
               " [--ids 11,12,...]\n";
  std::exit(2);
}

double number(const std::string& flag, const std::string& value)
{
  return rfid_stereo_nav::tools::cliNumber(flag, value, usage);
}

std::vector<int> idList(const std::string& text)
{
  std::vector<int> ids;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const double v = number("--ids", item);
    if (v < 0 || v != std::floor(v)) usage("--ids needs non-negative integers, got '" + item + "'");
    ids.push_back(static_cast<int>(v));
  }
  if (ids.empty()) usage("--ids needs at least one id");
  return ids;
}

std::string num(double v)
{
  if (!std::isfinite(v)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

struct Options
{
  std::string image_path;
  std::string right_path;  ///< empty: no stereo ranges
  PinholeIntrinsics intrinsics;
  LandmarkDetectorParams params;
  std::optional<std::vector<int>> ids;  ///< only these markers; none: all
};

/// The options of the command line; a bad argument exits through usage().
Options parseArgs(int argc, char** argv)
{
  Options o;
  PinholeIntrinsics& k = o.intrinsics;
  std::string ids_text;
  bool have_fx = false, have_fy = false, have_cx = false, have_cy = false, have_b = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--image")
      o.image_path = v;
    else if (a == "--right")
      o.right_path = v;
    else if (a == "--fx")
      k.fx = number(a, v), have_fx = true;
    else if (a == "--fy")
      k.fy = number(a, v), have_fy = true;
    else if (a == "--cx")
      k.cx = number(a, v), have_cx = true;
    else if (a == "--cy")
      k.cy = number(a, v), have_cy = true;
    else if (a == "--baseline-m")
      k.baseline_m = number(a, v), have_b = true;
    else if (a == "--marker-size-m")
      o.params.marker_size_m = number(a, v);
    else if (a == "--dictionary")
      o.params.dictionary = v;
    else if (a == "--ids")
      ids_text = v;
    else
      usage("unknown argument " + a);
  }
  if (o.image_path.empty() || !have_fx || !have_fy || !have_cx || !have_cy)
    usage("--image, --fx, --fy, --cx and --cy are required");
  if (!(k.fx > 0.0) || !(k.fy > 0.0)) usage("--fx and --fy must be > 0");
  if (o.right_path.empty() != !have_b) usage("--right and --baseline-m go together");
  if (have_b && !(k.baseline_m > 0.0)) usage("--baseline-m must be > 0");
  try {
    o.params.validate();
  } catch (const ConfigError& e) {
    usage(e.what());
  }
  if (!ids_text.empty()) o.ids = idList(ids_text);
  return o;
}

struct Result
{
  cv::Size image_size;
  bool stereo = false;  ///< a right image was given: the markers carry stereo ranges
  MarkerDetections found;
};

/// Reads the images and detects the markers. Throws when an image cannot be read or the
/// detection fails.
Result run(const Options& o)
{
  const cv::Mat left = cv::imread(o.image_path, cv::IMREAD_COLOR);
  if (left.empty()) throw std::runtime_error("cannot read image " + o.image_path);
  cv::Mat right;
  if (!o.right_path.empty()) {
    right = cv::imread(o.right_path, cv::IMREAD_COLOR);
    if (right.empty()) throw std::runtime_error("cannot read image " + o.right_path);
  }
  Result r;
  r.image_size = left.size();
  r.stereo = !right.empty();
  r.found = detectMarkers(left, r.stereo ? &right : nullptr, o.intrinsics, o.params,
                          o.ids ? &*o.ids : nullptr);
  return r;
}

/// The line of marker @p m.
void printMarker(const MarkerDetection& m, bool stereo)
{
  const cv::Point2d c = markerCentre(m.corners_px);
  std::printf(
      "marker %d: centre (%.2f, %.2f) px, bearing %.4f rad, elevation %.4f rad, "
      "position (%.3f, %.3f, %.3f) m",
      m.id, c.x, c.y, m.bearing_rad, m.elevation_rad, m.position_m[0], m.position_m[1],
      m.position_m[2]);
  if (stereo) std::printf(", stereo range %s m", num(m.stereo_range_m).c_str());
  std::printf("\n");
}

/// The JSON object of marker @p m.
std::string markerJson(const MarkerDetection& m, bool stereo)
{
  std::ostringstream json;
  json << "{\"id\": " << m.id << ", \"corners_px\": [";
  for (std::size_t j = 0; j < 4; ++j) {
    json << (j ? ", " : "") << "[" << num(m.corners_px[j].x) << ", " << num(m.corners_px[j].y)
         << "]";
  }
  json << "], \"bearing_rad\": " << num(m.bearing_rad)
       << ", \"elevation_rad\": " << num(m.elevation_rad) << ", \"position_m\": ["
       << num(m.position_m[0]) << ", " << num(m.position_m[1]) << ", " << num(m.position_m[2])
       << "], \"orientation_xyzw\": [" << num(m.orientation_xyzw[0]) << ", "
       << num(m.orientation_xyzw[1]) << ", " << num(m.orientation_xyzw[2]) << ", "
       << num(m.orientation_xyzw[3]) << "]";
  if (stereo) json << ", \"stereo_range_m\": " << num(m.stereo_range_m);
  json << "}";
  return json.str();
}

/// Prints the summary line, a line per marker and, last, the JSON array of the markers.
void report(const Result& r, const Options& o)
{
  const MarkerDetections& found = r.found;
  std::printf("landmark_detect: %s (%d x %d), dictionary %s: %zu marker(s)", o.image_path.c_str(),
              r.image_size.width, r.image_size.height, jsonEscape(o.params.dictionary).c_str(),
              found.markers.size());
  std::printf("; rejected: %d behind the camera, %d not expected", found.rejected_behind_camera,
              found.rejected_not_expected);
  if (r.stereo) std::printf(", %d without a stereo match", found.without_stereo_match);
  std::printf("\n");
  std::string json = "[";
  for (std::size_t i = 0; i < found.markers.size(); ++i) {
    printMarker(found.markers[i], r.stereo);
    json += (i ? ", " : "") + markerJson(found.markers[i], r.stereo);
  }
  json += "]";
  std::printf("%s\n", json.c_str());
}

}  // namespace

int main(int argc, char** argv)
{
  const Options options = parseArgs(argc, argv);
  Result result;
  try {
    result = run(options);
  } catch (const std::exception& e) {
    std::cerr << "landmark_detect: " << e.what() << "\n";
    return 1;
  }
  report(result, options);
  return 0;
}
