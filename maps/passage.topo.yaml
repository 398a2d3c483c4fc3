# The topological map of maps/passage.world.yaml: A, B in the wide part, C, D, F in the passage;
# edges in the code FFTTAA (maps/README.md), each listed both ways.
direction_tolerance_deg: 20
nodes:
  - {id: A, number: 41, x_m: 1.0, y_m: 0.0, tags: ["10004101", "10004102", "10004103", "10004104"]}
  - {id: B, number: 42, x_m: 4.0, y_m: 0.0, tags: ["10004201", "10004202", "10004203", "10004204"]}
  - {id: C, number: 43, x_m: 7.6, y_m: 0.0, tags: ["10004301", "10004302", "10004303", "10004304"]}
  - {id: D, number: 44, x_m: 11.8, y_m: 0.0, tags: ["10004401", "10004402", "10004403", "10004404"]}
  - {id: F, number: 45, x_m: 14.8, y_m: 0.0, tags: ["10004501", "10004502", "10004503", "10004504"]}
edges: ["414200", "424118", "424300", "434218", "434400", "444318", "444500", "454418"]
corridors:
  - {from: [-1.0, 0.0], to: [6.0, 0.0], half_width_m: 1.1}   # the wide part
  - {from: [4.5, 0.0], to: [16.0, 0.0], half_width_m: 0.9}   # the passage, joined inside the wide part
