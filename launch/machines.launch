<!-- The paper's two-computer split (REP 124 <machine> entries): the robot controller (the
     PC104 on the robot) runs the drivers and the tag localizer; the image processing runs on a
     second computer (the paper's notebook with the Bumblebee on IEEE 1394).
       roslaunch rfid_stereo_nav machines.launch robot_host:=robot vision_host:=notebook
     Both hosts need this package built and the same ROS_MASTER_URI; each machine's env-loader
     sources the package's setup (docs/hardware.md, "Two computers"). -->
<launch>
  <arg name="robot_host" default="robot" doc="host name or address of the robot's computer"/>
  <arg name="vision_host" default="notebook" doc="host name or address of the vision computer"/>
  <arg name="robot_user" default="robot" doc="ssh user on the robot"/>
  <arg name="vision_user" default="robot" doc="ssh user on the vision computer"/>
  <arg name="env_loader" default="/opt/rfid_stereo_nav/env.sh"
       doc="script on both hosts that sources the ROS and package environment, then exec's its arguments"/>

  <machine name="robot" address="$(arg robot_host)" user="$(arg robot_user)"
           env-loader="$(arg env_loader)" default="true"/>
  <machine name="vision" address="$(arg vision_host)" user="$(arg vision_user)"
           env-loader="$(arg env_loader)"/>

  <group>
    <!-- More worker threads than nodelets: see sim.launch. -->
    <node machine="robot" pkg="nodelet" type="nodelet" name="robot_manager" args="manager"
          required="true">
      <param name="num_worker_threads" value="12"/>
    </node>
    <include file="$(find rfid_stereo_nav)/launch/include/drivers.launch">
      <arg name="manager" value="robot_manager"/>
    </include>
    <include file="$(find rfid_stereo_nav)/launch/include/robot_frames.launch"/>
    <include file="$(find rfid_stereo_nav)/launch/include/tag_localizer.launch">
      <arg name="manager" value="robot_manager"/>
    </include>
  </group>

  <!-- The vision computer's manager, empty here: the nodelets that read the camera
       (perception, landmark_localizer, near_field) are loaded into it. -->
  <node machine="vision" pkg="nodelet" type="nodelet" name="vision_manager" args="manager">
    <param name="num_worker_threads" value="12"/>
  </node>
</launch>
