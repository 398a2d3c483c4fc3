// The simulator's configuration file (launch/config/simulator.yaml), loaded with errors that
// name the file and the key. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/sim/robot_simulator.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// An antenna of the simulated reader: its index and the TF frame of its mount.
struct SimAntennaFrame
{
  int id = 0;
  std::string frame;
};

struct SimCameraConfig
{
  /// Frames per simulated second [Hz]; 0 = no camera.
  double rate_hz = 10.0;
  /// TF frames of the two optical centres (REP 103 optical: z forward, x right, y down). The
  /// left one's pose in base_link comes from TF.
  std::string left_frame = "stereo_left_optical";
  std::string right_frame = "stereo_right_optical";
  StereoCameraModel model;
  RenderOptions render;
};

struct SimulatorConfig
{
  std::string world_file;  ///< absolute
  /// Nominal drive and amplifier protocol: the base driver's own file, so they cannot differ.
  std::string base_driver_config_file;  ///< absolute
  std::uint64_t seed = 1;
  /// Simulated seconds per wall second; 0 runs as fast as the machine allows.
  double real_time_factor = 1.0;
  /// Steps of the motors and of the base's true motion per simulated second [Hz].
  double physics_rate_hz = 200.0;
  /// ground_truth/odom and the ground-truth robot in TF [Hz of simulated time].
  double ground_truth_rate_hz = 50.0;
  /// ground_truth/objects and their TF frames [Hz of simulated time].
  double objects_rate_hz = 10.0;
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  /// Publish map -> odom fixed at the world's start pose: it stands in for a localization
  /// until one runs (it gives away only the start pose, as an operator's initial pose does).
  bool publish_map_to_odom = true;
  /// Where the device links are made: left_amplifier, right_amplifier, rfid_reader.
  std::string device_dir = "/tmp/rsn_sim";
  std::vector<SimAntennaFrame> antennas;
  SimCameraConfig camera;
  /// Everything but the antenna mounts, which come from TF (with the robot's radius and the
  /// walkers).
  RobotSimulatorParams robot;
};

/// Loads @p path; relative file paths are relative to it. Throws ConfigError.
SimulatorConfig loadSimulatorConfig(const std::string& path);

}  // namespace rfid_stereo_nav::core
