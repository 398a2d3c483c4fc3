# The navigator nodelet (src/nodelets/navigator_nodelet.cpp): the go_to_node action.
rate_hz: 20.0               # control rate [Hz]
speed_mps: 0.4              # cruising speed [m/s]
lookahead_m: 0.6            # pure pursuit: distance to the pursued point along the path [m]
goal_tolerance_m: 0.15      # arrived within this of the goal node [m]
max_angular_radps: 1.0      # [rad/s]
max_start_distance_m: 3.0   # a route starts from the nearest node, at most this far [m]
node_pass_distance_m: 1.5   # a node is passed when crossed at most this far from it [m]
pose_timeout_s: 1.0         # stop when the map -> base_link pose is older than this [s]
frame: map
base_frame: base_link
