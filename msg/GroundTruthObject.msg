# One tagged thing of the simulated world as it really is (simulator only; no estimator
# subscribes to ground_truth/*).

# The world file's id of the object ("chair_red", "node A tag 2"), and its tag.
string id
string tag_id
# As in TagEstimate: KIND_LANDMARK, KIND_OBSTACLE or KIND_PERSON.
uint8 kind
# As in TagEstimate: CLASS_CHAIR, CLASS_TABLE, CLASS_PERSON, CLASS_WALL_LANDMARK, ...
uint8 object_class
# Where the tag is, map frame [m]; orientation: yaw of the object (landmarks: the wall's
# normal towards the free space; people: their heading).
geometry_msgs/Pose pose
# Radius of the object's footprint [m] (landmarks: 0).
float32 radius_m
