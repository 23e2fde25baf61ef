workpieces:
  - name: box1
    sise: [1, 2]
    mass: -1
    pose: {}
    held_by: {gripper: g}
  - size: [0, .nan, 1]
frames:
  - name: box1
  - name: a/b
task:
  - {}
  - mvoe: x
  - sequence: []
  - move: {frame: a, onto: b, to: c, via: d, speed: 2}
  - wait: -1
