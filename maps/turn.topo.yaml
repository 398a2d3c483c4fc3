# The topological map of maps/turn.world.yaml: nodes A, B in the first leg, C, F in the second;
# edges in the code FFTTAA (maps/README.md), each listed both ways.
direction_tolerance_deg: 20
nodes:
  - {id: A, number: 21, x_m: 1.0, y_m: 0.0, tags: ["10002101", "10002102", "10002103", "10002104"]}
  - {id: B, number: 22, x_m: 4.5, y_m: 0.0, tags: ["10002201", "10002202", "10002203", "10002204"]}
  - {id: C, number: 23, x_m: 8.0, y_m: 4.0, tags: ["10002301", "10002302", "10002303", "10002304"]}
  - {id: F, number: 24, x_m: 8.0, y_m: 8.5, tags: ["10002401", "10002402", "10002403", "10002404"]}
edges: ["212200", "222118",   # A - B, along the first leg
        "222304", "232223",   # B - C, round the turn (via its corner; 49 and 229 deg)
        "232409", "242327"]   # C - F, along the second leg
via:
  - {edge: "222304", points: [[8.0, 0.0]]}
  - {edge: "232223", points: [[8.0, 0.0]]}
corridors:
  - {from: [-1.0, 0.0], to: [9.0, 0.0], half_width_m: 1.1}   # first leg, to the far wall
  - {from: [8.0, -1.1], to: [8.0, 10.0], half_width_m: 1.0}  # second leg, from the near wall
