# A short straight drive from node A towards B, for the sim rostest: 1.5 m at 0.3 m/s.
waypoints: [0.3, 0.0,   1.8, 0.0]   # x y pairs, map frame [m]
speed_mps: 0.3
lookahead_m: 0.5
goal_tolerance_m: 0.10
max_angular_radps: 1.0
start_delay_s: 2.0
goal_x_m: 1.8
goal_y_m: 0.0
