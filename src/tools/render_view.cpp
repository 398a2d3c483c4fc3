// render_view: one stereo pair of a world, as the robot's camera sees it, written as PNG
// (left, right, depth in colour, and the two side by side).
//
//   render_view --world maps/corridor.world.yaml [--x X --y Y --yaw YAW] [--time T] --out DIR

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

using namespace rfid_stereo_nav::core;

namespace
{

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "render_view: " << why
            << "\nusage: render_view --world FILE [--x M --y M --yaw RAD] [--time S] --out DIR\n";
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv)
{
  std::string world_file, out;
  double x = NAN, y = NAN, yaw = NAN, time_s = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--world") {
      world_file = v;
    } else if (a == "--out") {
      out = v;
    } else if (a == "--x") {
      x = std::stod(v);
    } else if (a == "--y") {
      y = std::stod(v);
    } else if (a == "--yaw") {
      yaw = std::stod(v);
    } else if (a == "--time") {
      time_s = std::stod(v);
    } else {
      usage("unknown argument " + a);
    }
  }
  if (world_file.empty() || out.empty()) usage("--world and --out are required");
  try {
    const World world = loadWorld(world_file);
    if (std::isnan(x)) x = world.start_x_m;
    if (std::isnan(y)) y = world.start_y_m;
    if (std::isnan(yaw)) yaw = world.start_yaw_rad;
    const Scene scene = buildScene(world, time_s);
    StereoRenderer renderer(StereoCameraModel{}, RenderOptions{});
    // The left optical frame, 1.0 m above the floor on a robot at (x, y, yaw), 6 cm left of
    // the camera's centre: optical z along the robot's heading, x to its right, y down.
    Eigen::Matrix3d base_to_optical;
    base_to_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    Eigen::Isometry3d left = Eigen::Isometry3d::Identity();
    left.linear() =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * base_to_optical;
    left.translation() =
        Eigen::Vector3d(x, y, 1.0) +
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(0.2, 0.06, 0.0);
    StereoFrame frame;
    const auto t0 = std::chrono::steady_clock::now();
    renderer.render(scene, left, frame);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    cv::Mat depth8, depth_colour;
    cv::Mat finite = frame.depth.clone();
    cv::patchNaNs(finite, 0.0);
    finite.convertTo(depth8, CV_8U, 255.0 / 12.0);
    cv::applyColorMap(depth8, depth_colour, cv::COLORMAP_TURBO);
    cv::Mat pair;
    cv::hconcat(frame.left, frame.right, pair);
    cv::imwrite(out + "/left.png", frame.left);
    cv::imwrite(out + "/right.png", frame.right);
    cv::imwrite(out + "/depth.png", depth_colour);
    cv::imwrite(out + "/pair.png", pair);
    std::printf("%zu triangles, stereo pair rendered in %.1f ms -> %s\n", scene.triangles.size(),
                ms, out.c_str());
  } catch (const std::exception& e) {
    std::cerr << "render_view: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
