// People in a depth image, the paper's way (its section 4): a histogram of the depths inside
// the region of interest, the segments that lie at one depth, their size and aspect ratio
// against a human model, the vertical and horizontal projection histograms that find the top
// of the head, the head's width and the head-shoulder part (2.5 to 3 head widths down), and
// Hu's seven moment invariants of that part against the mean of trained human patterns.
// ROS-free.
#pragma once

#include "rfid_stereo_nav/core/perception/obstacle_pose.h"
#include "rfid_stereo_nav/core/perception/stereo_matcher.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// The trained human pattern: the mean and spread of the head-shoulder part's Hu invariants
/// (each as -log10|h|, which brings the seven to comparable scales; the magnitude, since the
/// sign of the last ones flips in a mirror image), and the largest
/// distance from the mean that still counts as a person. Built by train_person_model from
/// rendered, labelled samples; stored as YAML (config/person_model.yaml).
struct PersonModel
{
  std::array<double, 7> hu_mean{};
  std::array<double, 7> hu_stddev{1, 1, 1, 1, 1, 1, 1};  ///< > 0
  /// Distance: root mean square of (hu - mean) / stddev over the seven [1].
  double distance_threshold = 3.0;
  int samples = 0;  ///< how many positives the mean came from (information only)

  /// Throws ConfigError for a non-positive spread or threshold.
  void validate() const;
};

/// Loads @p path (keys hu_mean, hu_stddev: 7 numbers each; distance_threshold; samples).
/// Throws ConfigError naming the file and key.
PersonModel loadPersonModel(const std::string& path);
/// Writes @p model as YAML that loadPersonModel() reads, with @p comment as a header line.
/// Throws std::runtime_error when the file cannot be written.
void savePersonModel(const std::string& path, const PersonModel& model, const std::string& comment);

/// The human model the segments are compared with (metres in the scene, not pixels, so one
/// model holds at every distance).
struct PersonDetectorParams
{
  /// The depth the detector is trained on: stereo at 1/downscale of the resolution (1, 2, 4)...
  int downscale = 2;
  /// ... without hole filling, which streaks a person's depth along the rows onto the wall
  /// behind and so joins them.
  StereoMatcherParams stereo = peopleStereo();
  double histogram_bin_m = 0.10;      ///< depth histogram bin [m]
  double min_range_m = 0.8;           ///< nearer depths are not searched [m]
  double max_range_m = 6.0;           ///< farther ones neither (stereo too coarse) [m]
  double segment_half_depth_m = 0.3;  ///< a segment: within this of its peak's depth [m]
  double floor_cut_m = 0.10;          ///< points lower than this are floor [m]
  int max_peaks = 4;                  ///< depth peaks examined, most populated first
  /// Opening of a segment's mask [px side, odd]: cuts the thin bridges stereo errors build
  /// between a person and a wall at the same depth.
  int open_px = 5;
  int close_px = 5;            ///< closing [px side, odd]: joins a body's parts
  int min_pixels = 150;        ///< smaller segments are noise
  double min_height_m = 1.10;  ///< top of the head above the floor [m]
  double max_height_m = 2.15;
  double min_width_m = 0.15;  ///< median row width of the segment (side views: 0.2) [m]
  double max_width_m = 0.90;  ///< (a person beside boxes widens the median row less than a wall)
  /// Visible height over median width of the segment (the model: 1.75 m over 0.45 m, 3.9;
  /// legs below the view lower it) [1].
  double min_aspect = 1.5;
  /// Change of depth between the segment's left and right thirds per metre across it: a
  /// person stands at one depth (front or side on), a wall seen at an angle does not [1].
  double max_depth_slope = 1.5;
  double head_band_m = 0.15;  ///< the head's width is measured over this much below the top [m]
  double min_head_width_m = 0.15;  ///< as measured, stereo's fattening of edges included [m]
  double max_head_width_m = 0.35;
  /// The head-shoulder part ends this many head widths below the top of the head (the paper:
  /// 2.5 to 3).
  double head_shoulder_head_widths = 2.75;
  /// Shoulders are at least this many head widths wide at the part's bottom row [1].
  /// The body is at most this many head widths wide: columns farther from the head's centre
  /// belong to something beside the person.
  double max_body_head_widths = 3.4;
  /// 1.1: a person seen from the side is hardly wider at the shoulders than at the head.
  double min_shoulder_head_ratio = 1.1;
  /**
   * A segment the image's top cuts, nearer than this, is taken for a person without the
   * head-shoulder test, by depth, width and flatness alone [m]; 0: never. Why:
   * docs/perception.md, people.
   */
  double head_cut_max_range_m = 2.5;
  /// Such a cut segment spans at least this much height [m].
  double min_cut_visible_height_m = 0.5;
  /**
   * Half the width a person is taken to have where the edge of the depth image (its side, or
   * the matcher's band without depth) cuts their segment [m]: the centre of what is seen would
   * put them nearer the image's middle (2-3 degrees at the edge of the view, 0.25 m at 5 m).
   * Their centre is this far from the seen edge, or the seen part's middle if that is farther.
   */
  double side_cut_half_width_m = 0.18;

  /// Throws ConfigError naming the bad field.
  void validate() const;

  static StereoMatcherParams peopleStereo()
  {
    StereoMatcherParams p;
    p.fill_holes_max_px = 0;
    p.algorithm = StereoMatcherParams::Algorithm::kBm;
    p.block_size = 7;
    return p;
  }
};

/// What the head-shoulder analysis of one segment found; the pieces the training tool and the
/// debug image use too.
struct HeadShoulder
{
  bool valid = false;
  std::string reject_reason;  ///< when not valid: which test failed
  cv::Rect part;              ///< the head-shoulder part, full-image pixels
  int head_width_px = 0;
  int shoulder_width_px = 0;
  std::array<double, 7> hu{};  ///< log-scaled invariants of the part's mask
};

/**
 * The head-shoulder part of a segment's @p mask (CV_8UC1, 255 inside, of @p bbox's size;
 * bbox in pixels of the image @p camera sees) at @p depth_m [m]: the top of the head from the
 * horizontal projection, the head's centre and width from the band below it (the vertical
 * projection, and the run of pixels at its centre), the part down to head_shoulder_head_widths
 * of it and a body's width around it, its Hu invariants.
 */
HeadShoulder analyseHeadShoulder(const cv::Mat& mask, const cv::Rect& bbox, double depth_m,
                                 const PinholeCamera& camera, const PersonDetectorParams& params);

/// Distance of @p hu from @p model (see PersonModel::distance_threshold).
double huDistance(const std::array<double, 7>& hu, const PersonModel& model);

struct PersonDetection
{
  cv::Rect bbox;  ///< the whole segment, full-image pixels
  HeadShoulder head_shoulder;
  double x_m = 0.0, y_m = 0.0;  ///< where the person stands, in the planar frame [m]
  double height_m = 0.0;        ///< top of the head above the floor [m]
  double width_m = 0.0;         ///< the segment's median row width [m]
  double range_m = 0.0;         ///< the segment's depth [m]
  /// Infinite for a near person whose head the image cuts (head_shoulder not analysed).
  double hu_distance = 0.0;
  bool head_seen = true;  ///< false: found by depth and size alone (see head_cut_max_range_m)
};

/// A segment at one depth that passed the size tests (before the head-shoulder test), with
/// its mask: what detectPeople() examines, exposed for training and debugging.
struct DepthSegment
{
  cv::Rect bbox;
  cv::Mat mask;  ///< CV_8UC1 of bbox's size
  double depth_m = 0.0;
  double top_m = 0.0, width_m = 0.0, visible_height_m = 0.0;
  double depth_slope = 0.0;  ///< see PersonDetectorParams::max_depth_slope [1]
  /// The image's top cuts it (a near person's head above the view): no head-shoulder test.
  bool head_cut = false;
  /// The edge of the depth cuts it on its left (-1: towards u = 0) or right (+1), or 0: the
  /// region's border or a column without any depth beside the segment's rows.
  int side_cut = 0;
  std::string reject_reason;  ///< empty when it passed the human model's size tests
};

/**
 * The segments of @p depth_m (CV_32FC1 along the optical axis [m], NaN: none) inside @p roi
 * at the histogram's peaks, each tested against the human model's size (height of its top
 * above the floor, width, aspect). @p optical_in_frame maps the optical frame into a frame
 * with z up and the floor at z = 0. Empty or off-image @p roi: none.
 */
std::vector<DepthSegment> depthSegments(const cv::Mat& depth_m, const cv::Rect& roi,
                                        const PinholeCamera& camera,
                                        const Eigen::Isometry3d& optical_in_frame,
                                        const PersonDetectorParams& params);

/**
 * The people inside @p roi: segments that pass the size tests, have a head-shoulder part and
 * whose invariants lie within the model's threshold, and near segments the image's top cuts
 * (head_cut_max_range_m); where two overlap, the one nearer the model. Throws
 * std::invalid_argument for a depth image that is not CV_32FC1.
 */
std::vector<PersonDetection> detectPeople(const cv::Mat& depth_m, const cv::Rect& roi,
                                          const PinholeCamera& camera,
                                          const Eigen::Isometry3d& optical_in_frame,
                                          const PersonModel& model,
                                          const PersonDetectorParams& params = {});

}  // namespace rfid_stereo_nav::core
