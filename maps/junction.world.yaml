# A T junction: a corridor 2.2 m wide along x, and at x = 6 a branch 2.0 m wide to the right
# (along -y) to node F; a chair before the junction, a table against the branch's wall, a walker
# crossing the junction along the corridor. Map frame: metres, radians. Tag ids are hex.
# Loaded by core::loadWorld (include/rfid_stereo_nav/core/sim/world.h).
name: junction
floor_texture: tiles
start: {x_m: 0.3, y_m: 0.0, yaw_rad: 0.0}
walls:
  - {from: [-1.0, 1.1], to: [13.0, 1.1], height_m: 2.5, texture: plaster}   # corridor, left
  - {from: [-1.0, -1.1], to: [5.0, -1.1], height_m: 2.5, texture: brick}    # right, to the branch
  - {from: [7.0, -1.1], to: [13.0, -1.1], height_m: 2.5, texture: brick}    # right, past it
  - {from: [-1.0, -1.1], to: [-1.0, 1.1], height_m: 2.5, texture: wood}
  - {from: [13.0, -1.1], to: [13.0, 1.1], height_m: 2.5, texture: wood}
  - {from: [5.0, -1.1], to: [5.0, -9.0], height_m: 2.5, texture: plaster}   # branch, right side
  - {from: [7.0, -1.1], to: [7.0, -9.0], height_m: 2.5, texture: plaster}   # branch, left side
  - {from: [5.0, -9.0], to: [7.0, -9.0], height_m: 2.5, texture: wood}
nodes:
  - {id: A, number: 31}
  - {id: B, number: 32}
  - {id: C, number: 33}
  - {id: D, number: 34}
  - {id: F, number: 35}
landmarks:  # per node: tags 1-2 on the left wall, 3-4 on the right, facing the way from A
  - {tag_id: "10003101", x_m: 0.415, y_m: 1.010, z_m: 1.20, node: A, index: 1, marker_id: 311, marker_facing_rad: 3.141593}
  - {tag_id: "10003102", x_m: 1.585, y_m: 1.010, z_m: 1.20, node: A, index: 2, marker_id: 312, marker_facing_rad: 3.141593}
  - {tag_id: "10003103", x_m: 0.415, y_m: -1.010, z_m: 1.20, node: A, index: 3, marker_id: 313, marker_facing_rad: 3.141593}
  - {tag_id: "10003104", x_m: 1.585, y_m: -1.010, z_m: 1.20, node: A, index: 4, marker_id: 314, marker_facing_rad: 3.141593}
  - {tag_id: "10003201", x_m: 2.915, y_m: 1.010, z_m: 1.20, node: B, index: 1, marker_id: 321, marker_facing_rad: 3.141593}
  - {tag_id: "10003202", x_m: 4.085, y_m: 1.010, z_m: 1.20, node: B, index: 2, marker_id: 322, marker_facing_rad: 3.141593}
  - {tag_id: "10003203", x_m: 2.915, y_m: -1.010, z_m: 1.20, node: B, index: 3, marker_id: 323, marker_facing_rad: 3.141593}
  - {tag_id: "10003204", x_m: 4.085, y_m: -1.010, z_m: 1.20, node: B, index: 4, marker_id: 324, marker_facing_rad: 3.141593}
  - {tag_id: "10003301", x_m: 9.915, y_m: 1.010, z_m: 1.20, node: C, index: 1, marker_id: 331, marker_facing_rad: 3.141593}
  - {tag_id: "10003302", x_m: 11.085, y_m: 1.010, z_m: 1.20, node: C, index: 2, marker_id: 332, marker_facing_rad: 3.141593}
  - {tag_id: "10003303", x_m: 9.915, y_m: -1.010, z_m: 1.20, node: C, index: 3, marker_id: 333, marker_facing_rad: 3.141593}
  - {tag_id: "10003304", x_m: 11.085, y_m: -1.010, z_m: 1.20, node: C, index: 4, marker_id: 334, marker_facing_rad: 3.141593}
  - {tag_id: "10003401", x_m: 6.910, y_m: -2.915, z_m: 1.20, node: D, index: 1, marker_id: 341, marker_facing_rad: 1.570796}
  - {tag_id: "10003402", x_m: 6.910, y_m: -4.085, z_m: 1.20, node: D, index: 2, marker_id: 342, marker_facing_rad: 1.570796}
  - {tag_id: "10003403", x_m: 5.090, y_m: -2.915, z_m: 1.20, node: D, index: 3, marker_id: 343, marker_facing_rad: 1.570796}
  - {tag_id: "10003404", x_m: 5.090, y_m: -4.085, z_m: 1.20, node: D, index: 4, marker_id: 344, marker_facing_rad: 1.570796}
  - {tag_id: "10003501", x_m: 6.910, y_m: -6.915, z_m: 1.20, node: F, index: 1, marker_id: 351, marker_facing_rad: 1.570796}
  - {tag_id: "10003502", x_m: 6.910, y_m: -8.085, z_m: 1.20, node: F, index: 2, marker_id: 352, marker_facing_rad: 1.570796}
  - {tag_id: "10003503", x_m: 5.090, y_m: -6.915, z_m: 1.20, node: F, index: 3, marker_id: 353, marker_facing_rad: 1.570796}
  - {tag_id: "10003504", x_m: 5.090, y_m: -8.085, z_m: 1.20, node: F, index: 4, marker_id: 354, marker_facing_rad: 1.570796}
obstacles:
  - id: red_chair
    tag_id: "23000001"
    x_m: 2.3
    y_m: -0.6
    yaw_rad: 2.0
    description: {kind: obstacle, object_class: chair, hue_min: 0, hue_max: 8, sat_min: 120,
                  val_min: 60, footprint_length_m: 0.45, footprint_width_m: 0.45,
                  radius_m: 0.32, height_m: 0.85, label: red chair}
  - id: table
    tag_id: "23000002"
    x_m: 5.33
    y_m: -5.5
    yaw_rad: 1.5708
    description: {kind: obstacle, object_class: table, hue_min: 10, hue_max: 25, sat_min: 80,
                  val_min: 50, footprint_length_m: 1.2, footprint_width_m: 0.6,
                  radius_m: 0.68, height_m: 0.75, label: wooden table}
people:
  - id: walker
    tag_id: "33000001"
    path: [11.5, 0.4, 1.5, -0.3]   # x0, y0, x1, y1: walked back and forth across the junction
    speed_mps: 0.6
    height_m: 1.75
    shirt_hue: 110
