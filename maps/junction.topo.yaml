# The topological map of maps/junction.world.yaml: A, B before the junction, C past it, D and
# F in the branch; edges in the code FFTTAA (maps/README.md), each listed both ways.
direction_tolerance_deg: 20
nodes:
  - {id: A, number: 31, x_m: 1.0, y_m: 0.0, tags: ["10003101", "10003102", "10003103", "10003104"]}
  - {id: B, number: 32, x_m: 3.5, y_m: 0.0, tags: ["10003201", "10003202", "10003203", "10003204"]}
  - {id: C, number: 33, x_m: 10.5, y_m: 0.0, tags: ["10003301", "10003302", "10003303", "10003304"]}
  - {id: D, number: 34, x_m: 6.0, y_m: -3.5, tags: ["10003401", "10003402", "10003403", "10003404"]}
  - {id: F, number: 35, x_m: 6.0, y_m: -7.5, tags: ["10003501", "10003502", "10003503", "10003504"]}
edges: ["313200", "323118",   # A - B
        "323300", "333218",   # B - C, across the junction
        "323431", "343213",   # B - D, into the branch (via the junction; 305 and 125 deg)
        "333422", "343304",   # C - D (via the junction; 218 and 38 deg)
        "343527", "353409"]   # D - F, down the branch
via:
  - {edge: "323431", points: [[6.0, 0.0]]}
  - {edge: "343213", points: [[6.0, 0.0]]}
  - {edge: "333422", points: [[6.0, 0.0]]}
  - {edge: "343304", points: [[6.0, 0.0]]}
corridors:
  - {from: [-1.0, 0.0], to: [13.0, 0.0], half_width_m: 1.1}   # the corridor
  - {from: [6.0, 0.0], to: [6.0, -9.0], half_width_m: 1.0}    # the branch
