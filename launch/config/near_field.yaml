# near_field: the nearest thing in the band the robot sweeps, from the whole stereo pair shrunk
# (src/nodelets/near_field_nodelet.cpp, core/perception/near_field.h); the navigator stops
# short of it (navigator.yaml: near_field). scripts/eval navigation runs the same file. Units
# are in the key names. Every key is optional; an unknown key is an error (typos fail loudly).

downscale: 4                 # the pair is shrunk by this before matching (160 x 120 of 640 x 480) [-]
num_disparities: 64          # disparity search of the shrunk pair, a multiple of 16: depths from about 0.4 m on [px]
half_width_m: 0.35           # the band: this far either side of base_link's x axis (the 0.30 m disc and 5 cm) [m]
min_height_m: 0.10           # lower points are the floor [m above the floor]
max_height_m: 2.00           # higher points are the ceiling [m above the floor]
max_range_m: 2.5             # further points are not near [m ahead of base_link]
min_points: 20               # the reading is the distance of the 20th nearest point in the band: a few wrong matches do not stop the robot [points]
base_frame: base_link        # the reading is along this frame's x axis
wall_margin_m: 0.10          # points this near the map's walls (where the robot believes itself) are the walls, left out: the planner keeps clear of them [m]; < 0: kept
map_frame: map               # the frame of the walls (the topological map's, ~map_file)
max_rate_hz: 5.0             # at most this many stereo frames processed [Hz]
sync_queue_size: 5           # left/right image + camera_info synchroniser queue [messages]
tf_timeout_s: 0.1            # wait this long for the camera's mount in base_link [s]
