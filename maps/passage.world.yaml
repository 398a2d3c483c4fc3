# A corridor 2.2 m wide that narrows at x = 6 to a passage 1.8 m wide with furniture along
# its walls: a table on the right, a sideboard on the left; a walker in the wide part. Around
# its circumscribed circle each piece would close the passage; its footprint leaves room.
# Map frame: metres, radians. Tag ids are hex. Loaded by core::loadWorld
# (include/rfid_stereo_nav/core/sim/world.h).
name: passage
floor_texture: wood
start: {x_m: 0.3, y_m: 0.0, yaw_rad: 0.0}
walls:
  - {from: [-1.0, 1.1], to: [6.0, 1.1], height_m: 2.5, texture: plaster}
  - {from: [-1.0, -1.1], to: [6.0, -1.1], height_m: 2.5, texture: brick}
  - {from: [-1.0, -1.1], to: [-1.0, 1.1], height_m: 2.5, texture: wood}
  - {from: [6.0, 1.1], to: [6.0, 0.9], height_m: 2.5, texture: wood}       # where it narrows
  - {from: [6.0, -1.1], to: [6.0, -0.9], height_m: 2.5, texture: wood}
  - {from: [6.0, 0.9], to: [16.0, 0.9], height_m: 2.5, texture: plaster}   # the passage
  - {from: [6.0, -0.9], to: [16.0, -0.9], height_m: 2.5, texture: brick}
  - {from: [16.0, -0.9], to: [16.0, 0.9], height_m: 2.5, texture: wood}
nodes:
  - {id: A, number: 41}
  - {id: B, number: 42}
  - {id: C, number: 43}
  - {id: D, number: 44}
  - {id: F, number: 45}
landmarks:  # per node: tags 1-2 on the left wall, 3-4 on the right, facing the way from A
  - {tag_id: "10004101", x_m: 0.415, y_m: 1.010, z_m: 1.20, node: A, index: 1, marker_id: 411, marker_facing_rad: 3.141593}
  - {tag_id: "10004102", x_m: 1.585, y_m: 1.010, z_m: 1.20, node: A, index: 2, marker_id: 412, marker_facing_rad: 3.141593}
  - {tag_id: "10004103", x_m: 0.415, y_m: -1.010, z_m: 1.20, node: A, index: 3, marker_id: 413, marker_facing_rad: 3.141593}
  - {tag_id: "10004104", x_m: 1.585, y_m: -1.010, z_m: 1.20, node: A, index: 4, marker_id: 414, marker_facing_rad: 3.141593}
  - {tag_id: "10004201", x_m: 3.415, y_m: 1.010, z_m: 1.20, node: B, index: 1, marker_id: 421, marker_facing_rad: 3.141593}
  - {tag_id: "10004202", x_m: 4.585, y_m: 1.010, z_m: 1.20, node: B, index: 2, marker_id: 422, marker_facing_rad: 3.141593}
  - {tag_id: "10004203", x_m: 3.415, y_m: -1.010, z_m: 1.20, node: B, index: 3, marker_id: 423, marker_facing_rad: 3.141593}
  - {tag_id: "10004204", x_m: 4.585, y_m: -1.010, z_m: 1.20, node: B, index: 4, marker_id: 424, marker_facing_rad: 3.141593}
  - {tag_id: "10004301", x_m: 7.015, y_m: 0.810, z_m: 1.20, node: C, index: 1, marker_id: 431, marker_facing_rad: 3.141593}
  - {tag_id: "10004302", x_m: 8.185, y_m: 0.810, z_m: 1.20, node: C, index: 2, marker_id: 432, marker_facing_rad: 3.141593}
  - {tag_id: "10004303", x_m: 7.015, y_m: -0.810, z_m: 1.20, node: C, index: 3, marker_id: 433, marker_facing_rad: 3.141593}
  - {tag_id: "10004304", x_m: 8.185, y_m: -0.810, z_m: 1.20, node: C, index: 4, marker_id: 434, marker_facing_rad: 3.141593}
  - {tag_id: "10004401", x_m: 11.215, y_m: 0.810, z_m: 1.20, node: D, index: 1, marker_id: 441, marker_facing_rad: 3.141593}
  - {tag_id: "10004402", x_m: 12.385, y_m: 0.810, z_m: 1.20, node: D, index: 2, marker_id: 442, marker_facing_rad: 3.141593}
  - {tag_id: "10004403", x_m: 11.215, y_m: -0.810, z_m: 1.20, node: D, index: 3, marker_id: 443, marker_facing_rad: 3.141593}
  - {tag_id: "10004404", x_m: 12.385, y_m: -0.810, z_m: 1.20, node: D, index: 4, marker_id: 444, marker_facing_rad: 3.141593}
  - {tag_id: "10004501", x_m: 14.215, y_m: 0.810, z_m: 1.20, node: F, index: 1, marker_id: 451, marker_facing_rad: 3.141593}
  - {tag_id: "10004502", x_m: 15.385, y_m: 0.810, z_m: 1.20, node: F, index: 2, marker_id: 452, marker_facing_rad: 3.141593}
  - {tag_id: "10004503", x_m: 14.215, y_m: -0.810, z_m: 1.20, node: F, index: 3, marker_id: 453, marker_facing_rad: 3.141593}
  - {tag_id: "10004504", x_m: 15.385, y_m: -0.810, z_m: 1.20, node: F, index: 4, marker_id: 454, marker_facing_rad: 3.141593}
obstacles:
  - id: table
    tag_id: "24000001"
    x_m: 9.7
    y_m: -0.58
    yaw_rad: 0.0
    description: {kind: obstacle, object_class: table, hue_min: 10, hue_max: 25, sat_min: 80,
                  val_min: 50, footprint_length_m: 1.2, footprint_width_m: 0.6,
                  radius_m: 0.68, height_m: 0.75, label: wooden table}
  - id: sideboard
    tag_id: "24000002"
    x_m: 13.3
    y_m: 0.63
    yaw_rad: 0.0
    description: {kind: obstacle, object_class: table, hue_min: 100, hue_max: 125, sat_min: 80,
                  val_min: 50, footprint_length_m: 1.2, footprint_width_m: 0.5,
                  radius_m: 0.65, height_m: 0.9, label: blue sideboard}
people:
  - id: walker
    tag_id: "34000001"
    path: [5.6, 0.5, 1.2, -0.4]    # x0, y0, x1, y1: walked back and forth in the wide part
    speed_mps: 0.5
    height_m: 1.68
    shirt_hue: 150
