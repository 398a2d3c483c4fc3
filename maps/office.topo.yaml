# The topological map of maps/office.world.yaml: its one landmark node beside the door (the
# centre of its four wall tags, map frame [m]); with no other node there are no edges.
nodes:
  - {id: O, number: 10, x_m: 1.5, y_m: 2.5, tags: ["10001001", "10001002", "10001003", "10001004"]}
edges: []
corridors:
  - {from: [0.0, 2.5], to: [6.0, 2.5], half_width_m: 2.5}  # the room, wall to wall
