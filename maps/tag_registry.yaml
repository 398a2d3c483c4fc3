# Tag registry: descriptions of tags whose 72-byte memory is blank or fails its checks
# (docs/tag_memory.md). Loaded by core::loadTagRegistry (include/rfid_stereo_nav/core/drivers/
# tag_registry.h); errors name this file and the entry.
#
# tags: tag id -> description. The tag id is the hex the reader reports (case-insensitive;
# quote it so YAML keeps leading zeros). The description keys are those of the tag_memory tool
# (`tag_memory encode --yaml`): kind and object_class are required, the rest default to 0
# (hue_max to 179, label to ""). Lengths in metres, map-frame coordinates in metres.
tags:
  # Landmark on the left wall of the corridor at node 1, first of the node's four tags.
  # The corridor is 2.33 m wide, so the wall is 1.165 m left of the centre line.
  "00A1B2C3D4E50001":
    kind: landmark
    object_class: wall_landmark
    hue_min: 100            # blue marker plate, OpenCV hue 0-179
    hue_max: 130
    sat_min: 120
    val_min: 60
    footprint_length_m: 0.20
    footprint_width_m: 0.02
    radius_m: 0.101         # sqrt(0.10^2 + 0.01^2)
    height_m: 0.20
    world_x_m: 2.000
    world_y_m: 1.165
    world_z_m: 1.200        # tag height above the floor
    node_id: 1
    node_index: 1
    label: "node 1 left wall"

  # Red office chair whose tag was never written.
  "00A1B2C3D4E50102":
    kind: obstacle
    object_class: chair
    hue_min: 0              # red; the upper red band (170-179) is not used by this chair
    hue_max: 10
    sat_min: 120
    val_min: 60
    footprint_length_m: 0.45
    footprint_width_m: 0.50
    radius_m: 0.336         # circumscribed radius r = sqrt(0.225^2 + 0.25^2)
    height_m: 0.85
    label: "red office chair"

  # Visitor badge: a person carrying the tag (no fixed position).
  "00A1B2C3D4E50203":
    kind: person
    object_class: person
    footprint_length_m: 0.50
    footprint_width_m: 0.30
    radius_m: 0.292         # sqrt(0.25^2 + 0.15^2)
    height_m: 1.70
    label: "visitor badge"
