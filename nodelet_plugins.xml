<library path="lib/librfid_stereo_nav_nodelets">
  <class name="rfid_stereo_nav/tag_localizer" type="rfid_stereo_nav::TagLocalizerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Per-tag recursive-Bayes posterior grids from RFID inventory cycles and the antenna
      poses in TF; publishes tag estimates, posterior grids and rviz markers.
    </description>
  </class>
  <class name="rfid_stereo_nav/base_driver" type="rfid_stereo_nav::BaseDriverNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Differential-drive base on two Maxon DES 50/5 amplifiers (one serial port each):
      cmd_vel with watchdog and emergency stop, odometry and TF, diagnostics, reconnection.
    </description>
  </class>
  <class name="rfid_stereo_nav/rfid_reader" type="rfid_stereo_nav::RfidReaderNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Driver of the RFID reader (serial): inventory cycles at a fixed rate published as
      rfid/inventory, tag memories read on first sight, diagnostics, reconnection.
    </description>
  </class>
  <class name="rfid_stereo_nav/simulator" type="rfid_stereo_nav::SimulatorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      The robot and its world in simulation: DES amplifiers and RFID reader on
      pseudo-terminals for the real drivers, the simulated clock, the stereo camera, and
      ground truth under ground_truth/.
    </description>
  </class>
  <class name="rfid_stereo_nav/waypoint_follower" type="rfid_stereo_nav::WaypointFollowerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Drives along a fixed list of waypoints (pure pursuit) for scripted runs and tests.
    </description>
  </class>
  <class name="rfid_stereo_nav/perception" type="rfid_stereo_nav::PerceptionNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Stereo perception inside the regions of interest of the tracked tags' posteriors:
      chairs, tables and boxes by colour from tag memory, with pose, r and r_err; lazy
      subscription to the stereo pair; debug image, markers and diagnostics.
    </description>
  </class>
  <class name="rfid_stereo_nav/navigator" type="rfid_stereo_nav::NavigatorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      The go_to_node action: the shortest route on the topological map of landmark nodes,
      followed with pure pursuit, with feedback (node passed, route ahead); publishes the
      route (nav_msgs/Path), the graph as markers and cmd_vel.
    </description>
  </class>
  <class name="rfid_stereo_nav/landmark_localizer" type="rfid_stereo_nav::LandmarkLocalizerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      The robot's pose from the printed markers of the landmark tags the RFID reader reads
      (least squares over bearings and stereo ranges, the paper's closed form beside it),
      fused with odometry by an EKF; publishes localization/pose and TF map -> odom.
    </description>
  </class>
  <class name="rfid_stereo_nav/near_field" type="rfid_stereo_nav::NearFieldNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      The nearest thing ahead in the band the robot sweeps, from the whole stereo pair
      shrunk: near_field/range (sensor_msgs/Range), which the navigator does not drive into.
    </description>
  </class>
</library>
