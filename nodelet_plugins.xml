<library path="lib/librfid_stereo_nav_nodelets">
  <class name="rfid_stereo_nav/tag_localizer" type="rfid_stereo_nav::TagLocalizerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Per-tag recursive-Bayes posterior grids from RFID inventory cycles and the antenna
      poses in TF; publishes tag estimates, posterior grids and rviz markers.
    </description>
  </class>
</library>
