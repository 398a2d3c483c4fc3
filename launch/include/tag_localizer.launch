<!-- tag_localizer loaded into an existing nodelet manager. -->
<launch>
  <arg name="manager" doc="name of the nodelet manager to load into"/>
  <arg name="config" default="$(find rfid_stereo_nav)/launch/config/tag_localizer.yaml"
       doc="tag_localizer configuration file (format: launch/config/tag_localizer.yaml)"/>
  <node pkg="nodelet" type="nodelet" name="tag_localizer"
        args="load rfid_stereo_nav/tag_localizer $(arg manager)" required="true">
    <param name="config_file" value="$(arg config)"/>
  </node>
</launch>
