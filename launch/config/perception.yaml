# perception: stereo inside the regions of interest the RFID posteriors give (paper section 4).
# Units are in the key names. Every key is optional; an unknown key is an error (typos fail).

map_frame: map               # fixed frame of rfid/tag_estimates and perception/* (REP 105)
min_tag_state: 0             # look for tags from this TagEstimate.state on: 0 tracking, 1 converged
max_rate_hz: 5.0             # at most this many stereo frames processed per second [Hz]
sync_queue_size: 5           # left/right image + camera_info synchroniser queue [messages]
tf_timeout_s: 0.1            # wait this long for the camera's transform at an image's stamp [s]
max_estimate_age_s: 5.0      # tag estimates older than this are not used [s]
base_frame: base_link        # the robot's frame (REP 105), for the person search region ahead of it

person_search:               # a walker's Bayes grid lags them: a person tag read lately is looked for ahead
  near_m: 0.9                # the region ahead of base_link along its heading, from here... [m]
  far_m: 5.5                 # ... to here [m]
  half_width_m: 1.2          # to either side of the heading [m] (the corridor)
  recent_s: 15.0             # a person tag read within this long is looked for [s]
  sure_margin_m: 0.4         # people were surely looked for this far inside the region and the view [m]

roi_margin_px: 10            # margin around each tag's projected region [px]
height_margin_m: 0.1         # added to the height from tag memory for the region [m]
disparity_margin_px: 4       # widening of the disparity range on each side [px]
max_num_disparities: 128     # the disparity search never exceeds this [px, multiple of 16]
credible_mass: 0.9           # mass of the posterior ellipse used as the region (0.9: 90% region)
max_region_area_m2: 4.0      # tags with a larger 90% region are not looked for [m^2]
min_depth_fraction: 0.02     # fewer region pixels with a disparity than this: "no depth" [0-1]
min_texture_grey: 1.5        # a region varying less (std dev) has no depth (black, saturated) [grey levels]

obstacle_gate_m: 0.5         # an obstacle found farther from its tag's posterior mean (beyond 2 sigma) is something else [m]
obstacle_downscale: 1        # obstacles' stereo at 1/this resolution (1, 2, 4); above 1: faster, coarser, less robust (docs/perception.md)

stereo:                      # the matcher (scripts/eval stereo measured these)
  algorithm: sgbm            # sgbm | bm
  block_size: 3              # matching window side [px], odd
  p1_per_pixel: 8            # SGBM smoothness P1 = p1 * channels * block^2
  p2_per_pixel: 32           # SGBM smoothness P2 = p2 * channels * block^2
  uniqueness_ratio: 20       # best match must beat the second by this [%]
  max_left_right_diff_px: 1  # left-right check [px]; negative: off
  fill_holes_max_px: 40      # fill holes from row neighbours this close [px]; 0: off
  median_px: 5               # median filter window [px]: 0, 3 or 5

blobs:                       # the paper's colour segmentation
  open_px: 3                 # opening's square element [px], odd (removes specks)
  close_px: 7                # closing's square element [px], odd (joins a blob's parts)
  min_pixels: 40             # smaller components are dropped [px]

people:                      # the people detector (core/perception/person_detector.h)
  model_file: person_model.yaml  # Hu-moment model from train_person_model (relative: this folder); absent: people not looked for
  downscale: 2               # stereo and segments at 1/downscale of the resolution: 1, 2 or 4
  min_range_m: 0.8           # depths searched for people [m]
  max_range_m: 6.0
  min_height_m: 1.10         # top of the head above the floor [m]
  max_height_m: 2.15
  head_cut_max_range_m: 2.5  # nearer, a segment the image's top cuts counts by depth and size alone (the head is out of view) [m]; 0: never
  side_cut_half_width_m: 0.18  # a person the side of the depth image cuts has their centre this far beyond the seen edge [m]
  gate_m: 0.5                # a person farther from the tag's posterior mean (beyond 2 sigma) is someone else [m]

noise:                       # the stereo measurement's covariance (DetectedObject.stereo_pose)
  disparity_sigma_px: 0.3    # disparity error [px]: depth sigma = z^2 / (f b) * this
  pixel_sigma_px: 2.0        # blob centre error across the viewing ray [px]
  model_sigma_m: 0.02        # the shape fit's own error on the floor [m]
  theta_sigma_rad: 0.09      # yaw error [rad]
