# An obstacle the scene declares, removed by its timeline while the task waits.
scene: remove_scene_obstacle
robots:
  - {name: ur10e, model: ur10e}
obstacles:
  - {name: wall, pose: {xyz: [0.0, 1.2, 0.3]}, shapes: [{box: [0.1, 0.1, 0.1]}]}
timeline:
  - {at: 0.1, remove_obstacle: wall}
task:
  - wait: 0.5
