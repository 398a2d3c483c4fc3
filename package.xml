<?xml version="1.0"?>
<package format="2">
  <name>rfid_stereo_nav</name>
  <version>0.1.0</version>
  <description>
    Navigation of an indoor service robot with RFID tags and stereo vision
    (Jia, Sheng, Takase): a recursive-Bayes posterior grid per RFID tag narrows
    down where tagged obstacles are, so that the stereo camera only processes
    the region the posterior points at.
  </description>
  <maintainer email="maintainers@rfid-stereo-nav.org">rfid_stereo_nav maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>rosbag</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>cv_bridge</depend>
  <depend>image_geometry</depend>
  <depend>message_filters</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <!-- System libraries by rosdep key (the Debian package name where they coincide);
       scripts/setup installs them on Debian 12. -->
  <depend>libmrpt-dev</depend>           <!-- mrpt-containers, mrpt-math: the posterior grids -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libopencv-dev</depend>         <!-- stereo matching, segmentation, Hu moments, HOG -->
  <depend>libopencv-contrib-dev</depend> <!-- aruco: the landmark markers -->
  <depend>ompl</depend>                  <!-- the local avoidance planner -->

  <!-- Nodes in Python: the frame grabber of sim.launch and the rostest checkers. -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosnode</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>libbenchmark-dev</test_depend>   <!-- scripts/bench -->
  <test_depend>python3-matplotlib</test_depend> <!-- scripts/eval's plots -->
  <test_depend>python3-yaml</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
