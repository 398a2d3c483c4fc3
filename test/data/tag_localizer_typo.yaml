# For test/ros/tag_localizer_bad_config.test: `cell_sise_m` is misspelt on purpose.
antennas:
  - id: 0
    frame: rfid_antenna_left
    sensor_model_file: ../../launch/config/sensor_model_simplified.yaml
posterior:
  cell_sise_m: 0.04
