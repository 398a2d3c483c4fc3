# A small office (6 m x 5 m) with a desk, two chairs, a coat rack and a seated visitor, and
# one landmark node on the walls beside the door. Map frame: metres, radians. Tag ids are hex.
name: office
floor_texture: wood
start: {x_m: 0.6, y_m: 2.5, yaw_rad: 0.0}
walls:
  - {from: [0.0, 0.0], to: [6.0, 0.0], height_m: 2.6, texture: plaster}
  - {from: [6.0, 0.0], to: [6.0, 5.0], height_m: 2.6, texture: plaster}
  - {from: [6.0, 5.0], to: [0.0, 5.0], height_m: 2.6, texture: brick}
  - {from: [0.0, 5.0], to: [0.0, 0.0], height_m: 2.6, texture: plaster}
nodes:
  - {id: O, number: 10}
landmarks:  # tags 1-2 on the north wall, 3-4 on the south wall, around x = 1.5
  - {tag_id: "10001001", x_m: 0.915, y_m: 5.0, z_m: 1.2, node: O, index: 1}
  - {tag_id: "10001002", x_m: 2.085, y_m: 5.0, z_m: 1.2, node: O, index: 2}
  - {tag_id: "10001003", x_m: 0.915, y_m: 0.0, z_m: 1.2, node: O, index: 3}
  - {tag_id: "10001004", x_m: 2.085, y_m: 0.0, z_m: 1.2, node: O, index: 4}
obstacles:
  - id: desk
    tag_id: "21000001"
    x_m: 4.6
    y_m: 3.9
    yaw_rad: 0.0
    description: {kind: obstacle, object_class: table, hue_min: 10, hue_max: 25, sat_min: 80,
                  val_min: 50, footprint_length_m: 1.4, footprint_width_m: 0.7,
                  radius_m: 0.79, height_m: 0.74, label: desk}
  - id: desk_chair
    tag_id: "21000002"
    x_m: 4.6
    y_m: 3.1
    yaw_rad: 1.57
    description: {kind: obstacle, object_class: chair, hue_min: 0, hue_max: 8, sat_min: 120,
                  val_min: 60, footprint_length_m: 0.5, footprint_width_m: 0.5,
                  radius_m: 0.35, height_m: 0.95, label: red office chair}
  - id: guest_chair
    tag_id: "21000003"
    x_m: 3.2
    y_m: 1.2
    yaw_rad: 0.6
    description: {kind: obstacle, object_class: chair, hue_min: 40, hue_max: 75, sat_min: 100,
                  val_min: 50, footprint_length_m: 0.45, footprint_width_m: 0.45,
                  radius_m: 0.32, height_m: 0.85, label: green chair}
people:
  - id: visitor
    tag_id: "31000001"
    path: [3.6, 1.4]
    height_m: 1.7
    shirt_hue: 150
