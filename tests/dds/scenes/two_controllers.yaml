# Two UR10e 1.4 m apart, each hosted by a controller of its own (`centric serve --robots`):
# box2 is in reach of both (the right one gets it there sooner), box1 of the left one only,
# box3 of the right one only. The waits give a test the time
# to stop the right controller and start it again between the picks.
scene: two-controllers

robots:
  - name: left
    model: ur10e
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
  - name: right
    model: ur10e
    base: {xyz: [1.4, 0, 0], rpy: [0, 0, 3.141592653589793]}
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]

grippers:
  - {name: left_cup, kind: vacuum, mount: left, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, io: {output: 1, input: 1}}
  - {name: right_cup, kind: vacuum, mount: right, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, io: {output: 1, input: 1}}

workpieces:
  - {name: box1, size: [0.2, 0.2, 0.2], mass: 2.0, pose: {xyz: [-0.5, -0.5, 0.1]}}
  - {name: box2, size: [0.2, 0.2, 0.2], mass: 2.0, pose: {xyz: [0.55, -0.5, 0.1]}}
  - {name: box3, size: [0.2, 0.2, 0.2], mass: 2.0, pose: {xyz: [1.9, -0.5, 0.1]}}
  - {name: pad1, size: [0.3, 0.3, 0.1], mass: 3.0, pose: {xyz: [-0.5, 0.5, 0.05]}}
  - {name: pad2, size: [0.3, 0.3, 0.1], mass: 3.0, pose: {xyz: [0.55, 0.5, 0.05]}}
  - {name: pad3, size: [0.3, 0.3, 0.1], mass: 3.0, pose: {xyz: [1.9, 0.5, 0.05]}}

task:
  - move: {frame: box1/bottom, onto: pad1/top}
  - wait: 4
  - move: {frame: box2/bottom, onto: pad2/top}
  - wait: 4
  - move: {frame: box3/bottom, onto: pad3/top}
