// Random test scenes for the stereo perception (evaluation, training, benchmarks): the
// corridor with one subject in front of the robot's camera, the posterior's credible region
// around it off by a typical error, and the truth to score against. The scenes come from the
// renderer's own geometry and the world file; the detectors see only images and tag memory.
#pragma once

#include "rfid_stereo_nav/core/sim/camera_mount.h"
#include "rfid_stereo_nav/core/sim/scene.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// What a person-detection sample holds.
enum class PeopleSampleKind
{
  kPersonAlone,      ///< a tagged person in the region
  kPersonWithDecoy,  ///< the person with a decoy beside them, both in the region
  kDecoyAlone,       ///< only a decoy where a person's posterior points (the person walked off)
};

/// The mix of the training and the evaluation: of every five samples, two a person alone,
/// two a person with a decoy, one a decoy alone (@p i counts from 0).
PeopleSampleKind peopleSampleKind(int i);

struct PerceptionSample
{
  World world;                ///< the corridor with the subject (other people removed)
  Eigen::Isometry3d optical;  ///< the left optical frame in the map
  double robot_x_m = 0.0, robot_y_m = 0.0, robot_yaw_rad = 0.0;
  /// The tag the region belongs to: its id and description (what the perception reads).
  std::string tag_id;
  TagDescription description;
  /// The posterior's 90 % region: the corners of a square around its (wrong) mean [m, map].
  std::vector<Eigen::Vector2d> region;
  Eigen::Vector2d posterior_mean{0, 0};
  /// The truth: the subject's id in the world (people: empty for kDecoyAlone), its position
  /// and yaw, and the decoy's id when there is one.
  std::string subject_id, decoy_id;
  double true_x_m = 0.0, true_y_m = 0.0, true_yaw_rad = 0.0;
};

/**
 * A chair of @p corridor (maps/corridor.world.yaml) at a random yaw, the robot 2.0-3.2 m from
 * it, looking at it within 5 deg; the region a 0.6 m square around a mean 0.15 m (1 sigma)
 * off. People are removed. Deterministic in @p seed.
 */
PerceptionSample makeChairSample(const World& corridor, std::uint64_t seed,
                                 const CameraMount& mount = {});

/**
 * A person (height 1.5-1.95 m, build 0.8-1.2, any shirt colour, facing any way) 2.6-4.5 m in
 * front of the robot in @p corridor (at least as far as the level camera needs to see the
 * head), and per @p kind a decoy (a coat rack, a stack of boxes or
 * a poster on the wall) beside them; the region a 0.8 m square around a mean 0.2 m (1 sigma)
 * off the person. Deterministic in @p seed.
 */
PerceptionSample makePeopleSample(const World& corridor, std::uint64_t seed, PeopleSampleKind kind,
                                  const CameraMount& mount = {});

/// The index into @p scene's objects of the object with @p id, or -1.
int sceneObjectIndex(const Scene& scene, const std::string& id);

/// The bounding box of the pixels of @p labels (StereoFrame::labels) showing @p object;
/// empty when none do.
cv::Rect labelBox(const cv::Mat& labels, int object);

/**
 * The object most of @p mask's pixels show (mask CV_8UC1 of @p bbox's size, bbox in pixels of
 * an image @p downscale times smaller than @p labels), -1 for the building, -2 for none.
 */
int majorityLabel(const cv::Mat& labels, const cv::Mat& mask, const cv::Rect& bbox, int downscale);

/// The detection criterion of the evaluation: @p box's centre inside @p truth and their
/// intersection over union at least @p min_iou.
bool matchesTruth(const cv::Rect& box, const cv::Rect& truth, double min_iou = 0.3);

}  // namespace rfid_stereo_nav::core
