obstacles:
  - {name: wall, pose: {xyz: [1, 0, 0]}, shapes: [{box: [0.1, 1, 1]}]}
timeline:
  - at: 0.5
    add_obstacle: {name: crate, pose: {xyz: [0.5, 0.2, 0.1]}, shapes: [{box: [0.2, 0.2, 0.2]}]}
  - {at: 1.25, move_obstacle: {name: crate, pose: {parent: wall, xyz: [0.6, 0.2, 0.1]}}}
  - at: 1.5
    add_obstacle: {name: rock, shapes: [{mesh: {file: rock.stl, scale: 0.001}, rpy: [0, 0, 1]}]}
  - {at: 2, remove_obstacle: wall}
  - {at: 3}
