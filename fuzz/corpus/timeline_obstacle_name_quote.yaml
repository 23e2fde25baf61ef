# A timeline obstacle whose name the world cannot hold: refused at the event (it once ended the
# program while the cell was built).
scene: q
robots:
  - {name: r, model: ur5e}
task:
  - wait: 1
timeline:
  - at: 0.3
    add_obstacle: {name: "wa'll", shapes: [{box: [0.1, 0.1, 0.1]}], pose: {xyz: [2, 0, 0.05]}}
