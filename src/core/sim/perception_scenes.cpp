#include "rfid_stereo_nav/core/sim/perception_scenes.h"

#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

namespace rfid_stereo_nav::core
{
namespace
{

/// Half the corridor's free width where people and decoys may stand [m] (walls at +-1.165).
constexpr double kFreeHalfWidthM = 0.75;

std::vector<Eigen::Vector2d> squareAround(const Eigen::Vector2d& centre, double half_side_m)
{
  std::vector<Eigen::Vector2d> corners;
  for (const double sx : {-half_side_m, half_side_m}) {
    for (const double sy : {-half_side_m, half_side_m})
      corners.push_back(centre + Eigen::Vector2d(sx, sy));
  }
  return corners;
}

double clearanceToObstacles(const World& w, double x, double y)
{
  double best = 1e9;
  for (const WorldObstacle& o : w.obstacles)
    best = std::min(best, std::hypot(o.x_m - x, o.y_m - y) - o.description.radius_m);
  return best;
}

}  // namespace

PeopleSampleKind peopleSampleKind(int i)
{
  switch (i % 5) {
    case 0:
    case 1:
      return PeopleSampleKind::kPersonAlone;
    case 2:
    case 3:
      return PeopleSampleKind::kPersonWithDecoy;
    default:
      return PeopleSampleKind::kDecoyAlone;
  }
}

PerceptionSample makeChairSample(const World& corridor, std::uint64_t seed,
                                 const CameraMount& mount)
{
  std::vector<std::size_t> chairs;
  for (std::size_t i = 0; i < corridor.obstacles.size(); ++i) {
    if (corridor.obstacles[i].description.object_class == ObjectClass::kChair) chairs.push_back(i);
  }
  if (chairs.empty()) throw std::invalid_argument(corridor.file + " has no chair");
  PerceptionSample s;
  s.world = corridor;
  s.world.people.clear();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  WorldObstacle& chair = s.world.obstacles[chairs[seed % chairs.size()]];
  chair.yaw_rad = (2.0 * uni(rng) - 1.0) * M_PI;
  // The robot in the corridor, 2.0-3.2 m from the chair (the level camera sees its seat from
  // 1.9 m), looking at it within 5 deg.
  for (int tries = 0; tries < 100; ++tries) {
    const double range = 2.0 + 1.2 * uni(rng),
                 bearing = (uni(rng) < 0.5 ? 0.0 : M_PI) + (2.0 * uni(rng) - 1.0) * 0.5;
    s.robot_x_m = chair.x_m - range * std::cos(bearing);
    s.robot_y_m = chair.y_m - range * std::sin(bearing);
    if (std::abs(s.robot_y_m) < 0.8) break;
  }
  s.robot_yaw_rad =
      std::atan2(chair.y_m - s.robot_y_m, chair.x_m - s.robot_x_m) + 0.087 * gauss(rng);
  s.optical = leftOpticalInMap(s.robot_x_m, s.robot_y_m, s.robot_yaw_rad, mount);
  s.tag_id = chair.tag_id;
  s.description = chair.description;
  s.posterior_mean = Eigen::Vector2d(chair.x_m + 0.15 * gauss(rng), chair.y_m + 0.15 * gauss(rng));
  s.region = squareAround(s.posterior_mean, 0.3);
  s.subject_id = chair.id;
  s.true_x_m = chair.x_m;
  s.true_y_m = chair.y_m;
  s.true_yaw_rad = chair.yaw_rad;
  return s;
}

PerceptionSample makePeopleSample(const World& corridor, std::uint64_t seed, PeopleSampleKind kind,
                                  const CameraMount& mount)
{
  PerceptionSample s;
  s.world = corridor;
  s.world.people.clear();
  s.world.decoys.clear();
  std::mt19937_64 rng(seed * 7919 + static_cast<std::uint64_t>(kind));
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  // Along the main corridor (x 0-15), looking +x or -x, the person 2.6-4.5 m ahead.
  // Far enough for the level camera to see the head (the top of its view rises 0.3 m per
  // metre): the robot meets people where its camera sees them above the waist.
  const StereoCameraModel camera;
  const double view_rise = 0.5 * camera.height / camera.fy();
  const double height_m = 1.5 + 0.45 * uni(rng);
  const double min_range_m = std::max(2.6, (height_m - mount.z_m) / view_rise + 0.4);
  double px = 0, py = 0, dir = 1;
  for (int tries = 0; tries < 200; ++tries) {
    dir = uni(rng) < 0.5 ? 1.0 : -1.0;
    const double range = min_range_m + (4.5 - min_range_m) * uni(rng);
    s.robot_x_m = dir > 0 ? 0.0 + (14.5 - range) * uni(rng) : 15.0 - (14.5 - range) * uni(rng);
    s.robot_y_m = (2.0 * uni(rng) - 1.0) * 0.5;
    px = s.robot_x_m + dir * range;
    py = (2.0 * uni(rng) - 1.0) * 0.6;
    if (clearanceToObstacles(s.world, px, py) > 0.7 && !(px > 5.6 && px < 8.4 && py > 0.4)) break;
  }
  s.robot_yaw_rad = std::atan2(py - s.robot_y_m, px - s.robot_x_m) + 0.087 * gauss(rng);
  s.optical = leftOpticalInMap(s.robot_x_m, s.robot_y_m, s.robot_yaw_rad, mount);

  WorldPerson person;
  person.id = "subject";
  person.tag_id = "3000F001";
  person.path = {Point2{px, py}};
  person.height_m = height_m;
  person.width_scale = 0.8 + 0.4 * uni(rng);
  person.shirt_hue = static_cast<std::uint8_t>(std::min(179.0, 180.0 * uni(rng)));
  person.description.kind = TagKind::kPerson;
  person.description.object_class = ObjectClass::kPerson;
  person.description.radius_m = 0.3;
  person.description.height_m = person.height_m;
  const double facing = (2.0 * uni(rng) - 1.0) * M_PI;
  person.facing_rad = facing;
  s.tag_id = person.tag_id;
  s.description = person.description;
  s.true_x_m = px;
  s.true_y_m = py;
  s.true_yaw_rad = facing;
  if (kind != PeopleSampleKind::kDecoyAlone) {
    s.world.people.push_back(person);
    s.subject_id = person.id;
  }
  if (kind != PeopleSampleKind::kPersonAlone) {
    WorldDecoy d;
    d.id = "decoy";
    const double pick = uni(rng);
    d.kind = pick < 0.45  ? DecoyKind::kCoatRack
             : pick < 0.8 ? DecoyKind::kBoxes
                          : DecoyKind::kPoster;
    d.hue = static_cast<std::uint8_t>(std::min(179.0, 180.0 * uni(rng)));
    d.height_m = d.kind == DecoyKind::kCoatRack ? 1.6 + 0.3 * uni(rng)
                 : d.kind == DecoyKind::kBoxes  ? 1.1 + 0.6 * uni(rng)
                                                : 1.7 + 0.3 * uni(rng);
    d.yaw_rad = (2.0 * uni(rng) - 1.0) * M_PI;
    if (kind == PeopleSampleKind::kDecoyAlone) {
      d.x_m = px + 0.15 * gauss(rng);
      d.y_m = std::clamp(py + 0.15 * gauss(rng), -kFreeHalfWidthM, kFreeHalfWidthM);
    } else {
      // Beside the person, across the corridor, at about the same depth.
      const double side = py > 0 ? -1.0 : 1.0;
      d.x_m = px + 0.3 * gauss(rng);
      d.y_m = std::clamp(py + side * (0.7 + 0.3 * uni(rng)), -kFreeHalfWidthM, kFreeHalfWidthM);
    }
    if (d.kind == DecoyKind::kPoster) {
      // On the wall on the decoy's side, facing into the corridor.
      const double wall = d.y_m >= 0 ? 1.165 : -1.165;
      d.y_m = wall;
      d.yaw_rad = wall > 0 ? -M_PI / 2 : M_PI / 2;
    }
    s.world.decoys.push_back(d);
    s.decoy_id = d.id;
  }
  s.posterior_mean = Eigen::Vector2d(px + 0.2 * gauss(rng), py + 0.2 * gauss(rng));
  s.region = squareAround(s.posterior_mean, 0.4);
  return s;
}

int sceneObjectIndex(const Scene& scene, const std::string& id)
{
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

cv::Rect labelBox(const cv::Mat& labels, int object)
{
  int x0 = labels.cols, y0 = labels.rows, x1 = -1, y1 = -1;
  for (int v = 0; v < labels.rows; ++v) {
    const std::int16_t* row = labels.ptr<std::int16_t>(v);
    for (int u = 0; u < labels.cols; ++u) {
      if (row[u] != object) continue;
      x0 = std::min(x0, u);
      x1 = std::max(x1, u);
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
  }
  return x1 < 0 ? cv::Rect() : cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

int majorityLabel(const cv::Mat& labels, const cv::Mat& mask, const cv::Rect& bbox, int downscale)
{
  std::map<int, int> votes;
  for (int v = 0; v < mask.rows; ++v) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(v);
    const int y = std::min(labels.rows - 1, (bbox.y + v) * downscale + downscale / 2);
    for (int u = 0; u < mask.cols; ++u) {
      if (!m[u]) continue;
      const int x = std::min(labels.cols - 1, (bbox.x + u) * downscale + downscale / 2);
      ++votes[labels.at<std::int16_t>(y, x)];
    }
  }
  int best = -2, count = 0;
  for (const auto& [label, n] : votes) {
    if (n > count) best = label, count = n;
  }
  return best;
}

bool matchesTruth(const cv::Rect& box, const cv::Rect& truth, double min_iou)
{
  if (box.empty() || truth.empty()) return false;
  const cv::Point centre(box.x + box.width / 2, box.y + box.height / 2);
  const double inter = (box & truth).area();
  return truth.contains(centre) && inter / (box.area() + truth.area() - inter) >= min_iou;
}

}  // namespace rfid_stereo_nav::core
