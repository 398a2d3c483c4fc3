# One tagged object the stereo camera found inside the region of interest its tag's posterior
# gave (perception nodelet). Frame: the array's header (map).

# The reader's identifier of the object's tag (as in TagEstimate.tag_id).
string tag_id
# As in TagEstimate: CLASS_CHAIR, CLASS_TABLE, CLASS_BOX, CLASS_PERSON, ...
uint8 object_class

# The fused estimate: the tag posterior's Gaussian (mean, covariance) multiplied with the
# stereo measurement's, in information form. position: centre of the footprint, map frame,
# z = 0 [m]; orientation: yaw theta of the object's x axis about +z [rad] (a chair: from its
# back towards its front; tables and boxes: modulo pi). Covariance: row-major 6x6 over
# (x, y, z, roll, pitch, yaw): x/y block fused [m^2], yaw the stereo fit's [rad^2], the
# unobserved z, roll, pitch 1e6.
geometry_msgs/PoseWithCovariance pose
# The stereo measurement alone (same frame and layout as pose): what tag_localizer multiplies
# into the tag's posterior grid as a Gaussian likelihood. Not fused, so that the posterior is
# not counted twice.
geometry_msgs/PoseWithCovariance stereo_pose

# Circumscribed radius r of the footprint, from the tag's memory [m].
float32 radius_m
# Uncertainty of the position to add to r for a safe clearance R = r + r_err [m]: twice the
# standard deviation along the major axis of the fused x/y covariance (2 * sqrt of its largest
# eigenvalue: about 86% of the mass lies within r_err in 2-D).
float32 radius_err_m
# Apparent size of the segmented blob at range_m: its image bbox height and width scaled by
# range / focal length [m] (partly hidden objects look smaller).
float32 height_m
float32 width_m
# Median distance of the object's 3-D points from the left camera's optical centre [m].
float32 range_m
# The chosen blob's bounding box in the rectified left image [px].
sensor_msgs/RegionOfInterest bbox
