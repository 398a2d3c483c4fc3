<!-- The whole stack on the simulated robot, in simulated time: the simulator (devices on
     pseudo-terminals, clock, stereo camera, ground truth), the real drivers, the fixed mounts
     and every estimator; optionally a scripted drive, the evaluator and rviz.
       roslaunch rfid_stereo_nav sim.launch                        (corridor, rviz, drive with cmd_vel
                                                                    or build/devel/lib/rfid_stereo_nav/go_to_node F)
       roslaunch rfid_stereo_nav sim.launch scenario:=corridor_pass metrics:=/tmp/m.json duration:=60
-->
<launch>
  <arg name="world" default="corridor" doc="a world of maps/: corridor | turn | junction | passage | office"/>
  <arg name="seed" default="1" doc="seed of every random process of the simulator"/>
  <arg name="rate" default="1.0" doc="real-time factor: simulated seconds per wall second (0: as fast as possible)"/>
  <arg name="headless" default="false" doc="no windows at all (rviz is not started)"/>
  <arg name="rviz" default="true" doc="open rviz with rviz/RVIZ_CONFIG.rviz (unless headless)"/>
  <arg name="rviz_config" default="sim" doc="the rviz view: sim (posteriors, odometry) | navigation (route, avoidance, localization)"/>
  <arg name="scenario" default="" doc="a scripted drive, launch/scenarios/NAME.yaml (empty: none, drive with cmd_vel)"/>
  <arg name="metrics" default="" doc="run the evaluator and write its metrics.json here (empty: no evaluator)"/>
  <arg name="duration" default="0" doc="evaluator: end the run after this many simulated seconds (0: never)"/>
  <arg name="goal" default="" doc="evaluator: the goal node of maps/WORLD.topo.yaml the run drives to (empty: a scenario's goal, or none)"/>
  <arg name="bag" default="" doc="record the run (no images: they would be 9 MB/s) to this bag (empty: none)"/>
  <arg name="bag_topics" default="/tf /tf_static /odom /ground_truth/odom /ground_truth/objects /rfid/inventory /rfid/tag_estimates /waypoint_follower/path /diagnostics -e /rfid/posterior/.*"
       doc="what the bag records"/>
  <arg name="frames_dir" default="" doc="save annotated left-camera frames here (scripts/grab_frames.py; empty: none)"/>
  <arg name="device_dir" default="/tmp/rsn_sim" doc="where the simulated devices' links are made"/>
  <arg name="perception" default="true" doc="run the stereo perception nodelet (refines the tag posteriors)"/>
  <arg name="navigation" default="true" doc="run the navigator (the go_to_node action) and the near field"/>
  <arg name="localization" default="$(eval world != 'office')" doc="run the landmark localizer (map -> odom from the landmark markers, started at the world's start pose, which the simulator publishes on initialpose); false: map -> odom fixed at the start (the office's landmarks carry no markers)"/>
  <arg name="manager" default="sim_manager" doc="name of the nodelet manager started here"/>
  <arg name="world_file" value="$(find rfid_stereo_nav)/maps/$(arg world).world.yaml"/>
  <arg name="scenario_file" value="$(find rfid_stereo_nav)/launch/scenarios/$(arg scenario).yaml"/>

  <param name="/use_sim_time" value="true"/>
  <!-- The nodelets' callbacks share the manager's worker threads: with as many threads as
       cores, a frame's perception or a Bayes update holds back the map -> odom broadcast and
       the odometry behind it, and the other nodes' lookups at their images' stamps fail.
       More threads than nodelets let the short callbacks run between the long ones. -->
  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
        required="true">
    <param name="num_worker_threads" value="12"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="simulator"
        args="load rfid_stereo_nav/simulator $(arg manager)" required="true">
    <param name="config_file" value="$(find rfid_stereo_nav)/launch/config/simulator.yaml"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="real_time_factor" value="$(arg rate)"/>
    <param name="device_dir" value="$(arg device_dir)"/>
    <param name="publish_map_to_odom" value="$(eval not localization)"/>
  </node>
  <include file="$(find rfid_stereo_nav)/launch/include/drivers.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="left_port" value="$(arg device_dir)/left_amplifier"/>
    <arg name="right_port" value="$(arg device_dir)/right_amplifier"/>
    <arg name="reader_port" value="$(arg device_dir)/rfid_reader"/>
  </include>
  <include file="$(find rfid_stereo_nav)/launch/include/robot_frames.launch"/>
  <include file="$(find rfid_stereo_nav)/launch/include/tag_localizer.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="map" value="$(arg world)"/>
  </include>
  <include if="$(arg perception)" file="$(find rfid_stereo_nav)/launch/include/perception.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <include if="$(arg localization)" file="$(find rfid_stereo_nav)/launch/include/landmark_localizer.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <include if="$(arg navigation)" file="$(find rfid_stereo_nav)/launch/include/navigation.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="map" value="$(arg world)"/>
  </include>

  <node if="$(eval scenario != '')" pkg="nodelet" type="nodelet" name="waypoint_follower"
        args="load rfid_stereo_nav/waypoint_follower $(arg manager)" required="true">
    <rosparam command="load" file="$(arg scenario_file)"/>
  </node>
  <node if="$(eval metrics != '')" pkg="rfid_stereo_nav" type="evaluator" name="evaluator"
        output="screen" required="true">
    <param name="world_file" value="$(arg world_file)"/>
    <param name="output" value="$(arg metrics)"/>
    <param name="duration_s" value="$(arg duration)"/>
    <param name="seed" value="$(arg seed)"/>
    <rosparam if="$(eval scenario != '')" command="load" file="$(arg scenario_file)"/>
    <param if="$(eval goal != '')" name="goal_node" value="$(arg goal)"/>
    <param if="$(eval goal != '')" name="topological_map_file"
           value="$(find rfid_stereo_nav)/maps/$(arg world).topo.yaml"/>
    <!-- The goal counts as reached by the truth, which drifts from the odometry the scripted
         drive stops on: a wider tolerance than the drive's own. -->
    <param name="goal_tolerance_m" value="0.30"/>
  </node>
  <node if="$(eval bag != '')" pkg="rosbag" type="record" name="recorder"
        args="-O $(arg bag) $(arg bag_topics)"/>
  <node if="$(eval frames_dir != '')" pkg="rfid_stereo_nav" type="grab_frames.py"
        name="grab_frames">
    <param name="out_dir" value="$(arg frames_dir)"/>
    <rosparam param="times_s">[4, 11, 21, 24]</rosparam>
  </node>
  <node if="$(eval rviz and not headless)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find rfid_stereo_nav)/rviz/$(arg rviz_config).rviz"/>
</launch>
