# The paper's experiment corridor (its section 7 and Fig. 18): a passage 233 cm wide with sets
# of four landmark tags on the walls, tags 117 cm apart along a wall, nodes A-F; node E lies on
# a side branch at C, so that the shortest route A -> F is A B C D F.
# Map frame: x along the corridor, y to the left; metres, radians. Tag ids are hex.
# Loaded by core::loadWorld (include/rfid_stereo_nav/core/sim/world.h); every key is checked.
name: corridor
floor_texture: tiles
start: {x_m: 0.3, y_m: 0.0, yaw_rad: 0.0}
walls:
  # main corridor, x from -1 to 16; the left wall has the branch's opening at x 6.0-8.0
  - {from: [-1.0, 1.165], to: [6.0, 1.165], height_m: 2.5, texture: plaster}
  - {from: [8.0, 1.165], to: [16.0, 1.165], height_m: 2.5, texture: plaster}
  - {from: [-1.0, -1.165], to: [16.0, -1.165], height_m: 2.5, texture: brick}
  - {from: [-1.0, -1.165], to: [-1.0, 1.165], height_m: 2.5, texture: wood}
  - {from: [16.0, -1.165], to: [16.0, 1.165], height_m: 2.5, texture: wood}
  # the branch towards E, along +y, 2.0 m wide
  - {from: [6.0, 1.165], to: [6.0, 6.0], height_m: 2.5, texture: plaster}
  - {from: [8.0, 1.165], to: [8.0, 6.0], height_m: 2.5, texture: plaster}
  - {from: [6.0, 6.0], to: [8.0, 6.0], height_m: 2.5, texture: wood}
nodes:
  - {id: A, number: 1}
  - {id: B, number: 2}
  - {id: C, number: 3}
  - {id: D, number: 4}
  - {id: F, number: 6}
  - {id: E, number: 5}
landmarks:  # per node: tags 1-2 on the left wall, 3-4 on the right wall;
  # marker_id: the printed AprilTag 36h11 marker beside each tag (node number * 10 + index).
  # Tag and print hang on a bracket 9 cm off the wall as a blade sign facing the way the robot
  # comes from A (marker_facing_rad): flat on the side walls they would be seen too obliquely.
  - {tag_id: "10000101", x_m: 0.415, y_m: 1.075, z_m: 1.20, node: A, index: 1, marker_id: 11, marker_facing_rad: 3.141593}
  - {tag_id: "10000102", x_m: 1.585, y_m: 1.075, z_m: 1.20, node: A, index: 2, marker_id: 12, marker_facing_rad: 3.141593}
  - {tag_id: "10000103", x_m: 0.415, y_m: -1.075, z_m: 1.20, node: A, index: 3, marker_id: 13, marker_facing_rad: 3.141593}
  - {tag_id: "10000104", x_m: 1.585, y_m: -1.075, z_m: 1.20, node: A, index: 4, marker_id: 14, marker_facing_rad: 3.141593}
  - {tag_id: "10000201", x_m: 3.415, y_m: 1.075, z_m: 1.20, node: B, index: 1, marker_id: 21, marker_facing_rad: 3.141593}
  - {tag_id: "10000202", x_m: 4.585, y_m: 1.075, z_m: 1.20, node: B, index: 2, marker_id: 22, marker_facing_rad: 3.141593}
  - {tag_id: "10000203", x_m: 3.415, y_m: -1.075, z_m: 1.20, node: B, index: 3, marker_id: 23, marker_facing_rad: 3.141593}
  - {tag_id: "10000204", x_m: 4.585, y_m: -1.075, z_m: 1.20, node: B, index: 4, marker_id: 24, marker_facing_rad: 3.141593}
  - {tag_id: "10000301", x_m: 8.715, y_m: 1.075, z_m: 1.20, node: C, index: 1, marker_id: 31, marker_facing_rad: 3.141593}
  - {tag_id: "10000302", x_m: 9.885, y_m: 1.075, z_m: 1.20, node: C, index: 2, marker_id: 32, marker_facing_rad: 3.141593}
  - {tag_id: "10000303", x_m: 8.715, y_m: -1.075, z_m: 1.20, node: C, index: 3, marker_id: 33, marker_facing_rad: 3.141593}
  - {tag_id: "10000304", x_m: 9.885, y_m: -1.075, z_m: 1.20, node: C, index: 4, marker_id: 34, marker_facing_rad: 3.141593}
  - {tag_id: "10000401", x_m: 11.415, y_m: 1.075, z_m: 1.20, node: D, index: 1, marker_id: 41, marker_facing_rad: 3.141593}
  - {tag_id: "10000402", x_m: 12.585, y_m: 1.075, z_m: 1.20, node: D, index: 2, marker_id: 42, marker_facing_rad: 3.141593}
  - {tag_id: "10000403", x_m: 11.415, y_m: -1.075, z_m: 1.20, node: D, index: 3, marker_id: 43, marker_facing_rad: 3.141593}
  - {tag_id: "10000404", x_m: 12.585, y_m: -1.075, z_m: 1.20, node: D, index: 4, marker_id: 44, marker_facing_rad: 3.141593}
  - {tag_id: "10000601", x_m: 14.215, y_m: 1.075, z_m: 1.20, node: F, index: 1, marker_id: 61, marker_facing_rad: 3.141593}
  - {tag_id: "10000602", x_m: 15.385, y_m: 1.075, z_m: 1.20, node: F, index: 2, marker_id: 62, marker_facing_rad: 3.141593}
  - {tag_id: "10000603", x_m: 14.215, y_m: -1.075, z_m: 1.20, node: F, index: 3, marker_id: 63, marker_facing_rad: 3.141593}
  - {tag_id: "10000604", x_m: 15.385, y_m: -1.075, z_m: 1.20, node: F, index: 4, marker_id: 64, marker_facing_rad: 3.141593}
  - {tag_id: "10000501", x_m: 6.090, y_m: 3.415, z_m: 1.20, node: E, index: 1, marker_id: 51, marker_facing_rad: -1.570796}
  - {tag_id: "10000502", x_m: 6.090, y_m: 4.585, z_m: 1.20, node: E, index: 2, marker_id: 52, marker_facing_rad: -1.570796}
  - {tag_id: "10000503", x_m: 7.910, y_m: 3.415, z_m: 1.20, node: E, index: 3, marker_id: 53, marker_facing_rad: -1.570796}
  - {tag_id: "10000504", x_m: 7.910, y_m: 4.585, z_m: 1.20, node: E, index: 4, marker_id: 54, marker_facing_rad: -1.570796}
obstacles:
  - id: red_chair
    tag_id: "20000001"
    x_m: 6.0
    y_m: 0.70
    yaw_rad: 1.2
    description: {kind: obstacle, object_class: chair, hue_min: 0, hue_max: 8, sat_min: 120,
                  val_min: 60, footprint_length_m: 0.45, footprint_width_m: 0.45,
                  radius_m: 0.32, height_m: 0.85, label: red chair}
  - id: blue_chair
    tag_id: "20000002"
    x_m: 10.6
    y_m: -0.80
    yaw_rad: -0.4
    description: {kind: obstacle, object_class: chair, hue_min: 100, hue_max: 125, sat_min: 120,
                  val_min: 60, footprint_length_m: 0.45, footprint_width_m: 0.45,
                  radius_m: 0.32, height_m: 0.85, label: blue chair}
  - id: table
    tag_id: "20000003"
    x_m: 2.5
    y_m: -0.75
    yaw_rad: 0.0
    description: {kind: obstacle, object_class: table, hue_min: 10, hue_max: 25, sat_min: 80,
                  val_min: 50, footprint_length_m: 1.2, footprint_width_m: 0.6,
                  radius_m: 0.67, height_m: 0.75, label: wooden table}
people:
  - id: visitor
    tag_id: "30000001"
    path: [13.5, -0.5, 7.5, 0.4]   # x0, y0, x1, y1: walked back and forth
    speed_mps: 0.6
    height_m: 1.75
    shirt_hue: 110
  - id: receptionist
    tag_id: "30000002"
    path: [7.0, 4.6]               # standing in the branch, near node E
    height_m: 1.62
    shirt_hue: 20
