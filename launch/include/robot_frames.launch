<!-- Fixed mounts on the robot (REP 105 base_link): the two RFID antennas, looking 45 deg
     left and right of the heading, as in launch/config/tag_localizer.yaml.
     static_transform_publisher args: x y z yaw pitch roll parent child (m, rad). -->
<launch>
  <node pkg="tf2_ros" type="static_transform_publisher" name="rfid_antenna_left_mount"
        args="0.25 0.10 0.40 0.785398 0 0 base_link rfid_antenna_left"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="rfid_antenna_right_mount"
        args="0.25 -0.10 0.40 -0.785398 0 0 base_link rfid_antenna_right"/>
</launch>
