<!-- The robot's side of the stack on the real hardware: drivers, the fixed antenna mounts in
     TF, and the tag localizer, in one nodelet manager.
       roslaunch rfid_stereo_nav robot.launch left_port:=/dev/ttyUSB0 right_port:=/dev/ttyUSB1 -->
<launch>
  <arg name="left_port" default="/dev/ttyS0"/>
  <arg name="right_port" default="/dev/ttyS1"/>
  <arg name="reader_port" default="/dev/ttyS2"/>
  <arg name="amplifier_baud" default="38400"/>
  <arg name="reader_baud" default="38400"/>
  <arg name="publish_tf" default="true"/>
  <arg name="rviz" default="false"/>
  <arg name="manager" default="robot_manager"/>
  <arg name="map" default=""
       doc="the topological map maps/NAME.topo.yaml whose corridors are the tag posteriors' free space; empty: a uniform prior"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
        required="true"/>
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
