<!-- RFID tag localization on a running robot (or anything publishing rfid/inventory and TF):
     roslaunch rfid_stereo_nav tag_localizer.launch rviz:=true -->
<launch>
  <arg name="rviz" default="false" doc="open rviz with rviz/tag_localization.rviz"/>
  <arg name="config" default="$(find rfid_stereo_nav)/launch/config/tag_localizer.yaml"
       doc="tag_localizer configuration file"/>
  <arg name="manager" default="rfid_manager" doc="name of the nodelet manager started here"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
        required="true"/>
  <include file="$(find rfid_stereo_nav)/launch/include/tag_localizer.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="config" value="$(arg config)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find rfid_stereo_nav)/rviz/tag_localization.rviz"/>
</launch>
