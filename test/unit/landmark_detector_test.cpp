// The marker detector against known geometry: markers drawn by OpenCV and warped by a known
// perspective onto a textured, noisy background; and markers rendered by the simulator in the
// corridor, against the tags' positions in the world.
#include "rfid_stereo_nav/core/perception/landmark_detector.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/sim/camera_mount.h"
#include "rfid_stereo_nav/core/sim/scene.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sys/wait.h>

using namespace rfid_stereo_nav::core;

namespace
{

double median(std::vector<double> v)
{
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double worst(const std::vector<double>& v)
{
  return v.empty() ? std::numeric_limits<double>::quiet_NaN()
                   : *std::max_element(v.begin(), v.end());
}

PinholeIntrinsics bumblebee()
{
  const StereoCameraModel cam;
  PinholeIntrinsics k;
  k.fx = cam.fx();
  k.fy = cam.fy();
  k.cx = cam.cx();
  k.cy = cam.cy();
  k.baseline_m = cam.baseline_m;
  return k;
}

constexpr int kScale = 4;  // the synthetic image is drawn 4x larger and averaged down

struct Synthetic
{
  cv::Mat image;  ///< CV_8UC1
  std::vector<int> ids;
  std::vector<std::array<cv::Point2d, 4>> corners;  ///< truth, in the final image [px]
};

/// Markers @p ids warped by random perspectives onto a textured background, with noise.
Synthetic syntheticImage(const std::vector<int>& ids, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const int w = 640, h = 480;
  // Background: blurred noise (texture at several scales) and a gradient.
  cv::Mat fine(h * kScale, w * kScale, CV_32FC1), coarse(h / 8, w / 8, CV_32FC1);
  cv::randu(fine, 0.0, 1.0);
  cv::randu(coarse, 0.0, 1.0);
  cv::GaussianBlur(fine, fine, cv::Size(0, 0), 3.0);
  cv::resize(coarse, coarse, fine.size(), 0, 0, cv::INTER_CUBIC);
  cv::Mat big(fine.size(), CV_32FC1);
  for (int y = 0; y < big.rows; ++y) {
    for (int x = 0; x < big.cols; ++x) {
      big.at<float>(y, x) = static_cast<float>(
          70.0 + 60.0 * x / big.cols + 120.0 * (fine.at<float>(y, x) - 0.5) +
          60.0 * coarse.at<float>(y, x));
    }
  }
  const cv::Ptr<cv::aruco::Dictionary> dict =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  Synthetic out;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    // The print: a white quiet zone of one cell around the 8 x 8 cells, 10 source px a cell.
    cv::Mat marker, print(100, 100, CV_8UC1, cv::Scalar(235));
    dict->drawMarker(ids[i], 80, marker, 1);
    marker.copyTo(print(cv::Rect(10, 10, 80, 80)));
    print.setTo(25, print < 128);
    // Where the print's outer corners go in the final image: side 60-130 px, any rotation,
    // a perspective of up to 12 % of the side per corner; markers in separate thirds.
    const double side = 60.0 + 70.0 * uni(rng);
    const double cx = (i + 0.5) * w / ids.size() + (uni(rng) - 0.5) * 40.0;
    const double cy = h / 2 + (uni(rng) - 0.5) * 150.0;
    const double angle = 2.0 * M_PI * uni(rng);
    std::vector<cv::Point2f> src{{-0.5f, -0.5f}, {99.5f, -0.5f}, {99.5f, 99.5f}, {-0.5f, 99.5f}};
    std::vector<cv::Point2f> dst;
    for (int k = 0; k < 4; ++k) {
      const double sx = (k == 1 || k == 2 ? 0.5 : -0.5) * side + (uni(rng) - 0.5) * 0.24 * side;
      const double sy = (k >= 2 ? 0.5 : -0.5) * side + (uni(rng) - 0.5) * 0.24 * side;
      const double x = cx + std::cos(angle) * sx - std::sin(angle) * sy;
      const double y = cy + std::sin(angle) * sx + std::cos(angle) * sy;
      // Final-image coordinates to the 4x image (pixel centres at integers in both).
      dst.emplace_back(static_cast<float>((x + 0.5) * kScale - 0.5),
                       static_cast<float>((y + 0.5) * kScale - 0.5));
    }
    const cv::Mat hom = cv::getPerspectiveTransform(src, dst);
    cv::Mat warped, mask;
    cv::Mat print_f;
    print.convertTo(print_f, CV_32FC1);
    cv::warpPerspective(print_f, warped, hom, big.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                        cv::Scalar(0));
    cv::warpPerspective(cv::Mat(print.size(), CV_32FC1, cv::Scalar(1.0f)), mask, hom, big.size(),
                        cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
    big = big.mul(1.0f - mask) + warped;
    // Truth: the black square's outer corners (source 9.5 and 89.5) through the homography.
    std::vector<cv::Point2d> square{{9.5, 9.5}, {89.5, 9.5}, {89.5, 89.5}, {9.5, 89.5}}, mapped;
    cv::perspectiveTransform(square, mapped, hom);
    std::array<cv::Point2d, 4> truth;
    for (std::size_t k = 0; k < 4; ++k) {
      truth[k] =
          cv::Point2d((mapped[k].x + 0.5) / kScale - 0.5, (mapped[k].y + 0.5) / kScale - 0.5);
    }
    out.ids.push_back(ids[i]);
    out.corners.push_back(truth);
  }
  cv::Mat small;
  cv::resize(big, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  cv::Mat noise(small.size(), CV_32FC1);
  cv::randn(noise, 0.0, 3.0);
  small += noise;
  small.convertTo(out.image, CV_8UC1);
  return out;
}

double bearingOf(const cv::Point2d& centre, const PinholeIntrinsics& k)
{
  return std::atan2(-(centre.x - k.cx) / k.fx, 1.0);
}

}  // namespace

TEST(LandmarkDetector, SyntheticMarkersUnderPerspective)
{
  const PinholeIntrinsics k = bumblebee();
  std::vector<double> corner_err, bearing_err;
  int missed = 0, wrong = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const std::vector<int> ids{static_cast<int>(seed * 13 % 587),
                               static_cast<int>(seed * 29 % 587 + 1)};
    const Synthetic s = syntheticImage(ids, seed);
    const MarkerDetections d = detectMarkers(s.image, nullptr, k, LandmarkDetectorParams{});
    for (std::size_t i = 0; i < s.ids.size(); ++i) {
      const auto m = std::find_if(d.markers.begin(), d.markers.end(),
                                  [&](const MarkerDetection& x) { return x.id == s.ids[i]; });
      if (m == d.markers.end()) {
        ++missed;
        ADD_FAILURE() << "seed " << seed << ": marker " << s.ids[i] << " not found";
        continue;
      }
      for (std::size_t c = 0; c < 4; ++c) {
        corner_err.push_back(cv::norm(m->corners_px[c] - s.corners[i][c]));
        EXPECT_LT(corner_err.back(), 0.5)
            << "seed " << seed << " marker " << s.ids[i] << " corner " << c;
      }
      const double truth = bearingOf(markerCentre(s.corners[i]), k);
      bearing_err.push_back(std::abs(m->bearing_rad - truth));
      EXPECT_LT(bearing_err.back(), 1e-3) << "seed " << seed;
      EXPECT_GT(m->position_m[2], 0.0);
      EXPECT_TRUE(std::isnan(m->stereo_range_m));
    }
    for (const MarkerDetection& m : d.markers) {
      if (std::find(s.ids.begin(), s.ids.end(), m.id) == s.ids.end()) ++wrong;
    }
  }
  EXPECT_EQ(missed, 0);
  EXPECT_EQ(wrong, 0);
  std::printf("synthetic: %zu corners, error median %.3f px worst %.3f px; bearing error median "
              "%.5f rad worst %.5f rad\n",
              corner_err.size(), median(corner_err), worst(corner_err), median(bearing_err),
              worst(bearing_err));
}

TEST(LandmarkDetector, ExpectedIdsFilterAndCount)
{
  const Synthetic s = syntheticImage({42, 300}, 7);
  const std::vector<int> only{300, 5};
  const MarkerDetections d =
      detectMarkers(s.image, nullptr, bumblebee(), LandmarkDetectorParams{}, &only);
  ASSERT_EQ(d.markers.size(), 1u);
  EXPECT_EQ(d.markers[0].id, 300);
  EXPECT_EQ(d.rejected_not_expected, 1);
  const std::vector<int> none;
  const MarkerDetections e =
      detectMarkers(s.image, nullptr, bumblebee(), LandmarkDetectorParams{}, &none);
  EXPECT_TRUE(e.markers.empty());
  EXPECT_EQ(e.rejected_not_expected, 2);
}

TEST(LandmarkDetector, NoMarkersGiveNothing)
{
  const Synthetic s = syntheticImage({}, 3);
  const MarkerDetections d =
      detectMarkers(s.image, &s.image, bumblebee(), LandmarkDetectorParams{});
  EXPECT_TRUE(d.markers.empty());
  EXPECT_EQ(d.rejected_behind_camera + d.rejected_not_expected + d.without_stereo_match, 0);
}

TEST(LandmarkDetector, BadInputThrows)
{
  const Synthetic s = syntheticImage({1}, 1);
  const LandmarkDetectorParams p;
  PinholeIntrinsics k = bumblebee();
  k.fx = 0.0;
  EXPECT_THROW(detectMarkers(s.image, nullptr, k, p), std::invalid_argument);
  k = bumblebee();
  k.fy = -811.0;
  EXPECT_THROW(detectMarkers(s.image, nullptr, k, p), std::invalid_argument);
  k = bumblebee();
  EXPECT_THROW(detectMarkers(cv::Mat(), nullptr, k, p), std::invalid_argument);
  const cv::Mat floats(480, 640, CV_32FC1, cv::Scalar(0.5));
  EXPECT_THROW(detectMarkers(floats, nullptr, k, p), std::invalid_argument);
  const cv::Mat small(240, 320, CV_8UC1, cv::Scalar(128));
  EXPECT_THROW(detectMarkers(s.image, &small, k, p), std::invalid_argument);
  k.baseline_m = 0.0;
  EXPECT_THROW(detectMarkers(s.image, &s.image, k, p), std::invalid_argument);
  LandmarkDetectorParams bad;
  bad.dictionary = "aruco_original";
  EXPECT_THROW(detectMarkers(s.image, nullptr, bumblebee(), bad), ConfigError);
  bad = LandmarkDetectorParams{};
  bad.marker_size_m = 0.0;
  EXPECT_THROW(bad.validate(), ConfigError);
}

namespace
{

struct Truth
{
  int id;
  std::array<cv::Point2d, 4> corners;
  std::array<cv::Point2d, 4> right_corners;  ///< in the right image
  cv::Vec3d centre_optical;
};

/// The world's markers as the left camera at @p optical_in_map sees them (all of them, with
/// their projected black-square corners, also those outside the image).
std::vector<Truth> truthMarkers(const World& w, const Eigen::Isometry3d& optical_in_map,
                                const PinholeIntrinsics& k)
{
  std::vector<Truth> out;
  const Eigen::Isometry3d map_to_optical = optical_in_map.inverse();
  for (const WorldLandmarkTag& l : w.landmarks) {
    if (l.marker_id < 0) continue;
    const Eigen::Vector3d n(std::cos(l.facing_rad), std::sin(l.facing_rad), 0.0);
    const Eigen::Vector3d u = Eigen::Vector3d::UnitZ().cross(n).normalized();
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    // The scene puts the print 3 mm off the wall.
    const Eigen::Vector3d c = Eigen::Vector3d(l.x_m, l.y_m, l.z_m) + 0.003 * n;
    const double h = 0.5 * kTagSquareM * 8.0 / kMarkerSquareCells;
    const Eigen::Vector3d corners[4] = {c - h * u + h * up, c + h * u + h * up, c + h * u - h * up,
                                        c - h * u - h * up};
    Truth t{l.marker_id, {}, {}, {}};
    bool in_front = true;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d q = map_to_optical * corners[i];
      if (q.z() <= 0.05) in_front = false;
      t.corners[static_cast<std::size_t>(i)] =
          cv::Point2d(k.fx * q.x() / q.z() + k.cx, k.fy * q.y() / q.z() + k.cy);
      t.right_corners[static_cast<std::size_t>(i)] =
          cv::Point2d(k.fx * (q.x() - k.baseline_m) / q.z() + k.cx, k.fy * q.y() / q.z() + k.cy);
    }
    if (!in_front) continue;
    const Eigen::Vector3d q = map_to_optical * c;
    t.centre_optical = cv::Vec3d(q.x(), q.y(), q.z());
    out.push_back(t);
  }
  return out;
}

}  // namespace

TEST(LandmarkDetector, RenderedCorridorMarkersFoundWithBearingAndRange)
{
  const World w = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  const Scene scene = buildScene(w, 0.0);
  const StereoCameraModel cam;
  const PinholeIntrinsics k = bumblebee();
  StereoRenderer renderer(cam, RenderOptions{});
  // Robot poses near one wall, turned towards the pair of tags of node A or B on the other
  // wall, 2.5-5 m from them (a camera looking along the corridor sees the wall prints too
  // obliquely to read).
  struct Pose
  {
    double x, y, target_x, target_y;
  };
  std::vector<Pose> poses;
  for (const double side : {-1.0, 1.0}) {
    for (const double x : {-0.9, -0.5}) poses.push_back({x, 0.85 * side, 1.0, -1.165 * side});
    for (const double x : {-0.5, 0.0, 0.5, 1.0}) {
      poses.push_back({x, 0.85 * side, 4.0, -1.165 * side});
    }
  }
  std::vector<double> bearing_err, range_err;
  int visible = 0, found_visible = 0, wrong = 0, ranged = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose& p = poses[i];
    for (const double yaw_offset : {-0.12, 0.0, 0.12}) {
      const double yaw = std::atan2(p.target_y - p.y, p.target_x - p.x) + yaw_offset;
      const Eigen::Isometry3d optical = leftOpticalInMap(p.x, p.y, yaw);
      StereoFrame f;
      renderer.render(scene, optical, f);
      const MarkerDetections d = detectMarkers(f.left, &f.right, k, LandmarkDetectorParams{});
      for (const Truth& t : truthMarkers(w, optical, k)) {
        const auto inImage = [&](const cv::Point2d& q) {
          return q.x >= 4 && q.y >= 4 && q.x <= cam.width - 5 && q.y <= cam.height - 5;
        };
        bool inside = true, inside_right = true;
        double min_edge = 1e9;
        for (std::size_t c = 0; c < 4; ++c) {
          const cv::Point2d& q = t.corners[c];
          if (!inImage(q)) inside = false;
          if (!inImage(t.right_corners[c])) inside_right = false;
          min_edge = std::min(min_edge, cv::norm(q - t.corners[(c + 1) % 4]));
        }
        const cv::Point2d centre = markerCentre(t.corners);
        if (!inside) continue;
        const float depth = f.depth.at<float>(static_cast<int>(std::lround(centre.y)),
                                              static_cast<int>(std::lround(centre.x)));
        const bool unoccluded = std::abs(depth - t.centre_optical[2]) < 0.05;
        const auto m = std::find_if(d.markers.begin(), d.markers.end(),
                                    [&](const MarkerDetection& x) { return x.id == t.id; });
        // Visible: in the image, not hidden, and at least 2 px per cell along every edge.
        if (!unoccluded || min_edge < 2.0 * 8) continue;
        ++visible;
        if (m == d.markers.end()) {
          ADD_FAILURE() << "pose " << i << " yaw " << yaw << ": marker " << t.id
                        << " visible (edge " << min_edge << " px) but not found";
          continue;
        }
        ++found_visible;
        const double truth_bearing = std::atan2(-t.centre_optical[0], t.centre_optical[2]);
        bearing_err.push_back(std::abs(m->bearing_rad - truth_bearing));
        const double truth_range = std::hypot(t.centre_optical[0], t.centre_optical[2]);
        if (!inside_right) continue;  // no range to expect
        if (truth_range <= 4.0 && std::isfinite(m->stereo_range_m)) {
          ++ranged;
          range_err.push_back(std::abs(m->stereo_range_m - truth_range));
        }
        if (truth_range <= 4.0 && !std::isfinite(m->stereo_range_m)) {
          ADD_FAILURE() << "marker " << t.id << " at " << truth_range << " m has no stereo range";
        }
      }
      // Every detection is a marker of the world near where the world puts it.
      for (const MarkerDetection& m : d.markers) {
        bool ok = false;
        for (const Truth& t : truthMarkers(w, optical, k)) {
          if (t.id == m.id && cv::norm(markerCentre(t.corners) - markerCentre(m.corners_px)) < 3.0)
            ok = true;
        }
        if (!ok) ++wrong;
      }
    }
  }
  EXPECT_GT(visible, 20);
  EXPECT_EQ(found_visible, visible);
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(ranged, 10);
  EXPECT_LT(median(bearing_err), 0.003);
  EXPECT_LT(median(range_err), 0.05);
  std::printf("rendered corridor: %d visible markers, %d found, %d wrong; bearing error median "
              "%.5f rad worst %.5f rad; stereo range error (<= 4 m, %d) median %.4f m worst "
              "%.4f m\n",
              visible, found_visible, wrong, median(bearing_err), worst(bearing_err), ranged,
              median(range_err), worst(range_err));
}

namespace
{

struct CliRun
{
  int exit_code = -1;
  std::string out;
};

/// Runs landmark_detect with @p args; stdout captured, stderr discarded.
CliRun landmarkDetect(const std::string& args)
{
  CliRun r;
  const std::string command = std::string(RSN_LANDMARK_DETECT) + " " + args + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string lastLine(const std::string& text)
{
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

}  // namespace

TEST(LandmarkDetectCli, PrintsTheMarkersAsJsonOnItsLastLine)
{
  const Synthetic s = syntheticImage({42, 300}, 11);
  const std::string image = testing::TempDir() + "/landmark_detect_cli.png";
  ASSERT_TRUE(cv::imwrite(image, s.image));
  const PinholeIntrinsics k = bumblebee();
  const std::string intrinsics = " --fx " + std::to_string(k.fx) + " --fy " +
                                 std::to_string(k.fy) + " --cx " + std::to_string(k.cx) +
                                 " --cy " + std::to_string(k.cy);
  const CliRun run = landmarkDetect("--image " + image + intrinsics +
                                 " --marker-size-m 0.12 --dictionary apriltag_36h11");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const YAML::Node json = YAML::Load(lastLine(run.out));
  ASSERT_TRUE(json.IsSequence()) << run.out;
  ASSERT_EQ(json.size(), 2u) << run.out;
  for (const YAML::Node& m : json) {
    const int id = m["id"].as<int>();
    const auto truth = std::find(s.ids.begin(), s.ids.end(), id);
    ASSERT_NE(truth, s.ids.end()) << id;
    const auto& corners = s.corners[static_cast<std::size_t>(truth - s.ids.begin())];
    ASSERT_EQ(m["corners_px"].size(), 4u);
    for (std::size_t c = 0; c < 4; ++c) {
      const cv::Point2d p(m["corners_px"][c][0].as<double>(), m["corners_px"][c][1].as<double>());
      EXPECT_LT(cv::norm(p - corners[c]), 0.5) << "marker " << id << " corner " << c;
    }
    EXPECT_NEAR(m["bearing_rad"].as<double>(), bearingOf(markerCentre(corners), k), 1e-3);
    EXPECT_EQ(m["position_m"].size(), 3u);
    EXPECT_GT(m["position_m"][2].as<double>(), 0.0);
    ASSERT_EQ(m["orientation_xyzw"].size(), 4u);
    double norm2 = 0.0;
    for (std::size_t i = 0; i < 4; ++i) norm2 += std::pow(m["orientation_xyzw"][i].as<double>(), 2);
    EXPECT_NEAR(norm2, 1.0, 1e-4);
    EXPECT_FALSE(m["stereo_range_m"]) << "no right image, no range";
  }

  const CliRun none = landmarkDetect("--image " + image + intrinsics + " --ids 5");
  ASSERT_EQ(none.exit_code, 0);
  EXPECT_EQ(lastLine(none.out), "[]");
}

TEST(LandmarkDetectCli, BadArgumentsAndUnreadableImages)
{
  const std::string intrinsics = " --fx 811 --fy 811 --cx 319.5 --cy 239.5";
  EXPECT_EQ(landmarkDetect("").exit_code, 2);
  EXPECT_EQ(landmarkDetect("--image x.png --fx 811").exit_code, 2);
  EXPECT_EQ(landmarkDetect("--image x.png --fx 0 --fy 811 --cx 1 --cy 1").exit_code, 2);
  EXPECT_EQ(landmarkDetect("--image x.png" + intrinsics + " --dictionary nope").exit_code, 2);
  EXPECT_EQ(landmarkDetect("--image x.png" + intrinsics + " --right y.png").exit_code, 2);
  EXPECT_EQ(landmarkDetect("--image x.png" + intrinsics + " --bogus 1").exit_code, 2);
  EXPECT_EQ(landmarkDetect("--image /nonexistent/x.png" + intrinsics).exit_code, 1);
}
