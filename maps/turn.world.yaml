# An L-shaped corridor: 2.2 m wide along x, then, after a right-angled turn to the left at
# x = 8, 2.0 m wide along y; a chair in the first leg, a table along the right-hand wall of the
# second and a walker there. Map frame: x along the first leg, y to the left; metres, radians.
# Tag ids are hex. Loaded by core::loadWorld (include/rfid_stereo_nav/core/sim/world.h).
name: turn
floor_texture: tiles
start: {x_m: 0.3, y_m: 0.0, yaw_rad: 0.0}
walls:
  - {from: [-1.0, 1.1], to: [7.0, 1.1], height_m: 2.5, texture: plaster}    # first leg, left
  - {from: [-1.0, -1.1], to: [9.0, -1.1], height_m: 2.5, texture: brick}    # first leg, right
  - {from: [-1.0, -1.1], to: [-1.0, 1.1], height_m: 2.5, texture: wood}
  - {from: [7.0, 1.1], to: [7.0, 10.0], height_m: 2.5, texture: plaster}    # second leg, left
  - {from: [9.0, -1.1], to: [9.0, 10.0], height_m: 2.5, texture: brick}     # second leg, right
  - {from: [7.0, 10.0], to: [9.0, 10.0], height_m: 2.5, texture: wood}
nodes:
  - {id: A, number: 21}
  - {id: B, number: 22}
  - {id: C, number: 23}
  - {id: F, number: 24}
landmarks:  # per node: tags 1-2 on the left wall, 3-4 on the right, facing the way from A
  - {tag_id: "10002101", x_m: 0.415, y_m: 1.010, z_m: 1.20, node: A, index: 1, marker_id: 211, marker_facing_rad: 3.141593}
  - {tag_id: "10002102", x_m: 1.585, y_m: 1.010, z_m: 1.20, node: A, index: 2, marker_id: 212, marker_facing_rad: 3.141593}
  - {tag_id: "10002103", x_m: 0.415, y_m: -1.010, z_m: 1.20, node: A, index: 3, marker_id: 213, marker_facing_rad: 3.141593}
  - {tag_id: "10002104", x_m: 1.585, y_m: -1.010, z_m: 1.20, node: A, index: 4, marker_id: 214, marker_facing_rad: 3.141593}
  - {tag_id: "10002201", x_m: 3.915, y_m: 1.010, z_m: 1.20, node: B, index: 1, marker_id: 221, marker_facing_rad: 3.141593}
  - {tag_id: "10002202", x_m: 5.085, y_m: 1.010, z_m: 1.20, node: B, index: 2, marker_id: 222, marker_facing_rad: 3.141593}
  - {tag_id: "10002203", x_m: 3.915, y_m: -1.010, z_m: 1.20, node: B, index: 3, marker_id: 223, marker_facing_rad: 3.141593}
  - {tag_id: "10002204", x_m: 5.085, y_m: -1.010, z_m: 1.20, node: B, index: 4, marker_id: 224, marker_facing_rad: 3.141593}
  - {tag_id: "10002301", x_m: 7.090, y_m: 3.415, z_m: 1.20, node: C, index: 1, marker_id: 231, marker_facing_rad: -1.570796}
  - {tag_id: "10002302", x_m: 7.090, y_m: 4.585, z_m: 1.20, node: C, index: 2, marker_id: 232, marker_facing_rad: -1.570796}
  - {tag_id: "10002303", x_m: 8.910, y_m: 3.415, z_m: 1.20, node: C, index: 3, marker_id: 233, marker_facing_rad: -1.570796}
  - {tag_id: "10002304", x_m: 8.910, y_m: 4.585, z_m: 1.20, node: C, index: 4, marker_id: 234, marker_facing_rad: -1.570796}
  - {tag_id: "10002401", x_m: 7.090, y_m: 7.915, z_m: 1.20, node: F, index: 1, marker_id: 241, marker_facing_rad: -1.570796}
  - {tag_id: "10002402", x_m: 7.090, y_m: 9.085, z_m: 1.20, node: F, index: 2, marker_id: 242, marker_facing_rad: -1.570796}
  - {tag_id: "10002403", x_m: 8.910, y_m: 7.915, z_m: 1.20, node: F, index: 3, marker_id: 243, marker_facing_rad: -1.570796}
  - {tag_id: "10002404", x_m: 8.910, y_m: 9.085, z_m: 1.20, node: F, index: 4, marker_id: 244, marker_facing_rad: -1.570796}
obstacles:
  - id: green_chair
    tag_id: "22000001"
    x_m: 3.0
    y_m: 0.55
    yaw_rad: 0.8
    description: {kind: obstacle, object_class: chair, hue_min: 40, hue_max: 75, sat_min: 120,
                  val_min: 60, footprint_length_m: 0.45, footprint_width_m: 0.45,
                  radius_m: 0.32, height_m: 0.85, label: green chair}
  - id: table
    tag_id: "22000002"
    x_m: 8.66
    y_m: 6.2
    yaw_rad: 1.5708
    description: {kind: obstacle, object_class: table, hue_min: 10, hue_max: 25, sat_min: 80,
                  val_min: 50, footprint_length_m: 1.2, footprint_width_m: 0.6,
                  radius_m: 0.68, height_m: 0.75, label: wooden table}
people:
  - id: walker
    tag_id: "32000001"
    path: [7.45, 9.2, 7.45, 2.0]   # x0, y0, x1, y1: walked back and forth along the second leg
    speed_mps: 0.6
    height_m: 1.72
    shirt_hue: 110
