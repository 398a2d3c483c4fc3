# Where one RFID tag is, from its recursive-Bayes posterior grid.

# frame_id: the map frame; stamp: time of the last update.
Header header
string tag_id

# Kind and class of the tagged object, from the tag's memory (UNKNOWN when unread).
uint8 KIND_UNKNOWN=0
uint8 KIND_LANDMARK=1
uint8 KIND_OBSTACLE=2
uint8 KIND_PERSON=3
uint8 kind
uint8 CLASS_UNKNOWN=0
uint8 CLASS_CHAIR=1
uint8 CLASS_TABLE=2
uint8 CLASS_PERSON=3
uint8 CLASS_BOX=4
uint8 CLASS_WALL_LANDMARK=5
uint8 CLASS_DOOR=6
uint8 object_class
# Free text from the tag's memory ("red chair"), empty when unread.
string label

# Position in the map frame [m] (z = 0, orientation identity: a tag's yaw is unknown).
# Covariance: row-major 6x6 over (x, y, z, roll, pitch, yaw); x/y block from the
# posterior [m^2], the unobserved entries 1e6.
geometry_msgs/PoseWithCovariance pose
# Area of the smallest set of cells holding 90% of the posterior mass [m^2].
float32 area90_m2
# Observations (detections and misses) that changed the posterior.
uint32 updates
# Inventory cycles in which the tag was seen.
uint32 detections
# Fraction of the last detection_buffer_cycles cycles in which the tag was seen.
float32 detection_rate

uint8 STATE_TRACKING=0
uint8 STATE_CONVERGED=1
uint8 STATE_LOST=2
uint8 state
# Last time the tag was seen.
time last_seen
