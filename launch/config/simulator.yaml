# simulator: the robot and its world (src/nodelets/simulator_nodelet.cpp). Units are in the
# key names; relative paths are relative to this file. ~world_file, ~seed, ~real_time_factor
# and ~device_dir can also be set as ROS params (launch/sim.launch). Unknown keys are errors.

world_file: ../../maps/corridor.world.yaml
base_driver_config_file: base_driver.yaml  # nominal wheels and DES protocol: the driver's own
seed: 1
real_time_factor: 1.0        # simulated seconds per wall second; 0 = as fast as possible
physics_rate_hz: 200.0       # motor and base steps per simulated second [Hz]
ground_truth_rate_hz: 50.0   # ground_truth/odom and its TF [Hz]
objects_rate_hz: 10.0        # ground_truth/objects and their TF frames [Hz]
map_frame: map
odom_frame: odom
base_frame: base_link
publish_map_to_odom: true    # map -> odom fixed at the start pose, until a localization runs
device_dir: /tmp/rsn_sim     # links left_amplifier, right_amplifier, rfid_reader are made here
robot_radius_m: 0.30         # the robot's disc: walkers give way to it, world_markers draw it [m]

antennas:                    # the reader's antennas and their mounts in TF (robot_frames.launch)
  - {id: 0, frame: rfid_antenna_left}
  - {id: 1, frame: rfid_antenna_right}

camera:                      # Point Grey Bumblebee, 6 mm lenses
  rate_hz: 10.0              # frames per simulated second; 0 = no camera [Hz]
  left_frame: stereo_left_optical
  right_frame: stereo_right_optical
  width: 640
  height: 480
  horizontal_fov_deg: 43.0
  baseline_m: 0.12
  k1: 0.0                    # radial distortion of both lenses; CameraInfo.D carries it
  k2: 0.0
  noise_sigma: 2.0           # image noise [grey levels]

base:                        # how the true wheels differ from the driver's nominal ones
  left_radius_error: 0.001   # true radius / nominal - 1 (a calibrated base: 0.1%)
  right_radius_error: -0.0005
  separation_error: 0.01     # true separation / nominal - 1
  slip_mean: 0.005           # mean slip of each wheel [-]
  slip_sigma: 0.004          # its standard deviation (Ornstein-Uhlenbeck) [-]
  slip_correlation_s: 0.5    # its correlation time [s]
  accel_slip_per_mps2: 0.02  # extra slip per m/s^2 of wheel acceleration [-]
encoder_noise_counts: 1.0    # jitter of each encoder read [counts], not accumulated

# The reads come from the RFID truth model (include/rfid_stereo_nav/core/sim/rfid_truth_model.h,
# docs/simulator.md), not from the filter's sensor model; every key optional.
rfid_truth:
  range_m: 4.3
  lobe_exponent: 7.0
rssi:
  at_1m_dbm: -45.0
  db_per_decade: 20.0
  sigma_db: 2.0

# The world's walking people (include/rfid_stereo_nav/core/sim/giving_way_walkers.h): they walk
# the line of their path and give way to the robot, as people in a corridor do. Every key
# optional.
walkers:
  give_way: true             # false: they walk their path whatever stands on it (the stress test)
  pass_gap_m: 0.25           # gap they keep passing the robot, surface to surface [m]
  squeeze_gap_m: 0.08        # least gap they pass with where there is no room for more [m]
  heed_ahead_m: 3.0          # how far ahead on their way they heed the robot [m]
  side_speed_mps: 0.3        # how fast they step sideways [m/s]
  wait_gap_m: 0.5            # with no way past, they stop this far from the robot [m]
  patience_s: 4.0            # waited this long, they go back to where it can pass [s]
  wall_gap_m: 0.05           # least gap to walls and furniture when stepping aside [m]
