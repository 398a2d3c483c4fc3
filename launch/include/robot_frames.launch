<!-- Fixed mounts on the robot (REP 105 base_link): the two RFID antennas, looking 45 deg
     left and right of the heading, as in launch/config/tag_localizer.yaml, and the Bumblebee
     stereo camera, 1.0 m up and level (so it sees heads; include/rfid_stereo_nav/core/sim/camera_mount.h
     is the same mount for the tools), with its two optical frames (REP 103
     optical: z forward, x right, y down) 12 cm apart.
     static_transform_publisher args: x y z yaw pitch roll parent child (m, rad). -->
<launch>
  <node pkg="tf2_ros" type="static_transform_publisher" name="rfid_antenna_left_mount"
        args="0.25 0.10 0.40 0.785398 0 0 base_link rfid_antenna_left"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="rfid_antenna_right_mount"
        args="0.25 -0.10 0.40 -0.785398 0 0 base_link rfid_antenna_right"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="stereo_camera_mount"
        args="0.20 0 1.00 0 0 0 base_link stereo_camera"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="stereo_left_optical_mount"
        args="0 0.06 0 -1.570796 0 -1.570796 stereo_camera stereo_left_optical"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="stereo_right_optical_mount"
        args="0 -0.06 0 -1.570796 0 -1.570796 stereo_camera stereo_right_optical"/>
</launch>
