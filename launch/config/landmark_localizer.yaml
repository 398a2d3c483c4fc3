# landmark_localizer: the robot's pose from the landmark tags' printed markers, fused with
# odometry into map -> odom (src/nodelets/landmark_localizer_nodelet.cpp, core/localization/);
# scripts/eval navigation runs the same file. Units are in the key names. Every key is
# optional; an unknown key is an error (typos fail loudly).

landmark_timeout_s: 10.0     # a landmark read this long ago is still looked for in the images [s]
min_markers: 2               # fewer markers give no fix (two with stereo ranges fix the pose)
closed_form_memory_s: 3.0    # the closed form's four tags may include markers this recent, carried forward by odometry [s]; 0: this frame's only
max_fix_sigma_m: 0.25        # a fix less certain than this (1 sigma) is not used [m]
map_frame: map
odom_frame: odom
base_frame: base_link
max_rate_hz: 5.0             # at most this many stereo frames processed [Hz]
sync_queue_size: 5           # left/right image + camera_info synchroniser queue [messages]
tf_timeout_s: 0.1            # wait this long for the odometry at an image's stamp [s]
publish_rate_hz: 20.0        # map -> odom broadcast, at most once per odometry message [Hz]
transform_tolerance_s: 0.1   # map -> odom stamped this far ahead (as AMCL does) [s]

initial_pose:                # where the robot is put down; rviz's 2D Pose Estimate resets it
  x_m: 0.3                   # maps/corridor.world.yaml's start [m]
  y_m: 0.0
  yaw_rad: 0.0
  sigma_m: 0.05              # [m]
  sigma_rad: 0.03            # [rad]

markers:                     # printed AprilTag 36h11 markers (ids in the tags' memory)
  dictionary: apriltag_36h11
  marker_size_m: 0.12        # side of the black square: 8 of the 10 cells of a 15 cm print [m]
  max_row_difference_px: 2.0 # stereo: a marker's corners on rows at most this far apart [px]
  min_disparity_px: 0.5      # stereo: nearer than this disparity is too far to range [px]
  corner_sigma_px: 0.5       # noise of a corner's position, for the bearing's sigma [px]
  disparity_sigma_px: 0.3    # noise of the corners' disparity, for the range's sigma [px]

least_squares:               # Levenberg-Marquardt over all bearings and stereo ranges
  max_iterations: 30
  huber_threshold: 3.0       # residuals beyond this many sigmas weigh less (0: plain) [-]
  max_condition: 1.0e9       # more ill-conditioned normal equations: no fix [-]

ekf:                         # odometry noise per metre and radian travelled, and the gate
  trans_noise_m2_per_m: 4.0e-4
  rot_noise_rad2_per_rad: 1.0e-3
  rot_noise_rad2_per_m: 2.0e-4
  gate_chi2: 11.34           # Mahalanobis^2 beyond this rejects a fix (chi2, 3 dof, 99 %)
