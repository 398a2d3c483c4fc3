<!-- Tag localization on a recorded bag, in simulated time:
     roslaunch rfid_stereo_nav replay.launch bag:=$(rospack find rfid_stereo_nav)/test/data/rfid_pass_seed7.bag -->
<launch>
  <arg name="bag" doc="bag with rfid/inventory, /tf and /tf_static"/>
  <arg name="rate" default="1.0" doc="playback speed factor"/>
  <arg name="rviz" default="true" doc="open rviz with rviz/tag_localization.rviz"/>
  <arg name="loop" default="false" doc="play the bag in a loop (the posteriors reset each time)"/>
  <arg name="config" default="$(find rfid_stereo_nav)/launch/config/tag_localizer.yaml"
       doc="tag_localizer configuration file"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="nodelet" type="nodelet" name="rfid_manager" args="manager" output="screen"
        required="true"/>
  <include file="$(find rfid_stereo_nav)/launch/include/tag_localizer.launch">
    <arg name="manager" value="rfid_manager"/>
    <arg name="config" value="$(arg config)"/>
  </include>
  <node unless="$(arg loop)" pkg="rosbag" type="play" name="player"
        args="--clock -d 2 -r $(arg rate) $(arg bag)"/>
  <node if="$(arg loop)" pkg="rosbag" type="play" name="player"
        args="--clock -d 2 -r $(arg rate) --loop $(arg bag)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find rfid_stereo_nav)/rviz/tag_localization.rviz"/>
</launch>
