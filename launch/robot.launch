<!-- The robot's side of the stack on the real hardware: drivers, the fixed antenna mounts in
     TF, and the tag localizer, in one nodelet manager.
       roslaunch rfid_stereo_nav robot.launch left_port:=/dev/ttyUSB0 right_port:=/dev/ttyUSB1 reader_port:=/dev/ttyUSB2
     Wiring, mounts and the motor signs: docs/hardware.md. -->
<launch>
  <arg name="left_port" default="/dev/ttyS0" doc="serial port of the left wheel's DES amplifier"/>
  <arg name="right_port" default="/dev/ttyS1" doc="serial port of the right wheel's DES amplifier"/>
  <arg name="reader_port" default="/dev/ttyS2" doc="serial port of the RFID reader"/>
  <arg name="amplifier_baud" default="38400" doc="both amplifiers' baud rate (DES system parameter 0)"/>
  <arg name="reader_baud" default="38400" doc="the RFID reader's baud rate"/>
  <arg name="publish_tf" default="true" doc="publish odom -> base_link (false with an external filter)"/>
  <arg name="rviz" default="false" doc="open rviz with rviz/tag_localization.rviz"/>
  <arg name="manager" default="robot_manager" doc="name of the nodelet manager started here"/>
  <arg name="map" default=""
       doc="the topological map maps/NAME.topo.yaml whose corridors are the tag posteriors' free space; empty: a uniform prior"/>

  <!-- The nodelets' callbacks share the manager's worker threads: with as many threads as
       cores, a frame's perception or a Bayes update holds back the map -> odom broadcast and
       the odometry behind it, and the other nodes' lookups at their images' stamps fail.
       More threads than nodelets let the short callbacks run between the long ones. -->
  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
        required="true">
    <param name="num_worker_threads" value="12"/>
  </node>
  <include file="$(find rfid_stereo_nav)/launch/include/drivers.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="left_port" value="$(arg left_port)"/>
    <arg name="right_port" value="$(arg right_port)"/>
    <arg name="reader_port" value="$(arg reader_port)"/>
    <arg name="amplifier_baud" value="$(arg amplifier_baud)"/>
    <arg name="reader_baud" value="$(arg reader_baud)"/>
    <arg name="publish_tf" value="$(arg publish_tf)"/>
  </include>
  <include file="$(find rfid_stereo_nav)/launch/include/robot_frames.launch"/>
  <include file="$(find rfid_stereo_nav)/launch/include/tag_localizer.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="map" value="$(arg map)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find rfid_stereo_nav)/rviz/tag_localization.rviz"/>
</launch>
