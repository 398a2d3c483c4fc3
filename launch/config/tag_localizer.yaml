# tag_localizer: one recursive-Bayes posterior grid per RFID tag (paper section 3).
# Units are in the key names; relative file paths are relative to this file.
# Every key is optional except `antennas`; an unknown key is an error (typos fail loudly).

map_frame: map               # fixed frame of posteriors and estimates (REP 105)
publish_rate_hz: 2.0         # rate of rfid/tag_estimates, rfid/markers, rfid/posterior/* [Hz]
tf_timeout_s: 0.2            # wait this long for a cycle's antenna transforms, then drop them [s]

# The reader's antennas: index as in RfidInventory.antennas, TF frame (x along the boresight,
# y to the left), and the sensor model P(seen | tag position in the antenna frame).
antennas:
  - id: 0
    frame: rfid_antenna_left
    sensor_model_file: sensor_model_table.yaml
  - id: 1
    frame: rfid_antenna_right
    sensor_model_file: sensor_model_table.yaml

tag_registry_file: ../../maps/tag_registry.yaml  # descriptions of tags with blank memory

use_negative_information: true  # update on misses too; false reproduces the paper
pre_detection_history_s: 0.0    # misses of the last seconds before a first detection [s]
max_tracked_tags: 256           # posteriors kept; beyond, the longest-lost tag is evicted
lost_timeout_s: 20.0            # a tag not seen for this long is LOST [s]
converged_area_m2: 0.1          # 90% region at most this -> CONVERGED [m^2] (paper sim: 0.1)
detection_buffer_cycles: 10     # length of the detection buffer [cycles] (paper: 10)
estimate_point: argmax          # argmax (paper: most probable cell) or mean
position_min_interval_s: 1.0    # a tag takes one stereo measurement (perception/obstacles) per this [s]

posterior:
  initial_size_m: 4.0           # side of the grid made at the first detection [m] (paper: 4)
  cell_size_m: 0.04             # cell side [m] (paper: 0.04)
  max_size_m: 10.0              # the grid never grows beyond this side [m]
  grow_step_m: 1.0              # a side moves out by this when the mass reaches it [m]
  border_cells: 2               # width of the border band that triggers growth [cells]
  growth_check_interval: 10     # check growth every this many updates
  growth_relative_probability: 0.01  # cells above this fraction of the peak hold mass
  growth_max_region_fraction: 0.5  # no growth while such cells cover more of the grid
  likelihood_weight: 1.0        # exponent of each cycle's likelihood, (0, 1]; < 1 widens
                                # the posterior for correlated cycles (docs/tag_localization.md)
  credible_mass: 0.9            # mass of the credible region reported as area90_m2
  outside_free_space_prior: 1.0e-3  # prior density beyond the corridors of ~map_file, relative
                                # to inside them, (0, 1]; 1: uniform (no map: uniform)
  max_history: 3000             # observations kept for exact regrowth [observations]
