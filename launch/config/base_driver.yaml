# base_driver: the two Maxon DES 50/5 amplifiers of the differential-drive base.
# Units are in the key names. Ports, baud and mounting signs can also be set as ROS params
# (~left_port, ~right_port, ~baud, ~left_sign, ~right_sign, ~publish_tf; launch/include/drivers.launch).
# Every key is optional; an unknown key is an error.

control_rate_hz: 50.0        # set-points, encoder reads and odometry [Hz]
odom_frame: odom             # REP 105
base_frame: base_link
publish_tf: true             # odom -> base_link; false when an external filter publishes it
cmd_vel_timeout_s: 0.5       # no cmd_vel for this long: zero speed at once [s]
reconnect_initial_s: 0.5     # wait after a lost amplifier, doubled per failed attempt [s]
reconnect_max_s: 8.0         # ... up to this [s]
max_consecutive_failures: 3  # failed exchanges in a row before an amplifier counts as lost
status_every: 10             # status words read every this many control periods
baud: 38400                  # both amplifiers (DES system parameter 0 = 3)

drive:
  wheel_radius_m: 0.075
  wheel_separation_m: 0.45   # between the wheels' contact points [m]
  gear_ratio: 26.0           # motor turns per wheel turn
  left_sign: 1               # positive rpm (counter-clockwise at the shaft) drives forward: +1
  right_sign: -1             # the right motor is mounted mirrored
  max_linear_mps: 0.6
  max_angular_radps: 1.5
  max_linear_accel_mps2: 0.5
  max_angular_accel_radps2: 2.0
  max_motor_rpm: 8000.0      # never above startup.max_speed_rpm

odometry:
  slip_fraction: 0.02        # wheel travel standard deviation per metre travelled [m/m]

amplifier:                   # docs/des_protocol.md
  word_order: low_first      # of 32-bit parameter values (UNCERTAIN): low_first | high_first
  encoder_counter_param: 143 # (UNCERTAIN: one source says 142)
  rotor_position_param: 136  # (UNCERTAIN: one source says 135)
  encoder_counts_per_line: 4 # quadrature: counter increments per encoder line
  ack_timeout_s: 0.05        # wait for each acknowledge / answer byte [s]
  max_retries: 2             # further attempts of a failed command
  max_answer_repeats: 2      # answer frames re-asked after a bad CRC

startup:                     # written to both amplifiers with SetTempParam at connection
  sys_config_bits: 4096      # parameter 1; bit 12 (enable by software) is required
  encoder_lines_per_turn: 500  # parameter 20 [lines/turn]; odometry uses x encoder_counts_per_line
  max_speed_rpm: 8000        # parameter 17 [rpm]
  acceleration_rpm_per_s: 5000  # parameter 18 [rpm/s]
  peak_current_ma: 10000     # parameter 14 [mA]
  max_continuous_current_ma: 5000  # parameter 15 [mA]
  speed_p_gain_raw: 100      # parameter 5 [device units]
  speed_i_gain_raw: 50       # parameter 6 [device units]
  ready_timeout_s: 1.5       # wait for enabled, not braking, no error [s]
  poll_period_s: 0.05        # between status polls during start-up [s]
