<!-- tag_localizer loaded into an existing nodelet manager. -->
<launch>
  <arg name="manager" doc="name of the nodelet manager to load into"/>
  <arg name="config" default="$(find rfid_stereo_nav)/launch/config/tag_localizer.yaml"
       doc="tag_localizer configuration file (format: launch/config/tag_localizer.yaml)"/>
  <arg name="map" default=""
       doc="the topological map maps/NAME.topo.yaml whose corridors are the posteriors' free space (posterior.outside_free_space_prior); empty: a uniform prior"/>
  <node pkg="nodelet" type="nodelet" name="tag_localizer"
        args="load rfid_stereo_nav/tag_localizer $(arg manager)" required="true">
    <param name="config_file" value="$(arg config)"/>
    <param unless="$(eval map == '')" name="map_file"
           value="$(find rfid_stereo_nav)/maps/$(arg map).topo.yaml"/>
  </node>
</launch>
