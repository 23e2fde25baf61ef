scene: demo
description: two boxes
control:
  cycle: 0.002
  following_error_limit: 0.02
robots:
  - name: ur10e
    model: ur10e
    base: {xyz: [0, 0, 0.8], rpy_deg: [0, 0, 90]}
    joints: [0, -1.5, 1.5, 0, 0, 0]
  - name: arm2
    urdf: models/arm.urdf
grippers:
  - name: suction
    mount: ur10e
    mass: 0.3
    size: [0.05, 0.05, 0.12]
    tcp: {xyz: [0, 0, 0.12]}
  - name: jaws
    kind: parallel_jaw
    mount: arm2
    mount_pose: {rpy: [0, 0, 0.25]}
    stroke: 0.08
    actuation_time: 0.25
    max_payload: 3
    grip_force: 50
workpieces:
  - name: box1
    size: [0.2, 0.3, 0.1]
    mass: 1.5
    pose: {parent: table/top, xyz: [0.1, 0.2, 0.05], rpy: [0, 0, 0.5]}
    frames:
      - {name: handle, xyz: [0, 0, 0.05]}
      - {name: tip, parent: handle, rpy_deg: [180, 0, 0]}
  - name: box2
    size: [0.1, 0.1, 0.1]
    mass: 0.5
    held_by: {gripper: jaws, site: grip_top}
fixtures:
  - name: table
    pose: {xyz: [1, 0, 0]}
    shapes:
      - {box: [1.2, 0.8, 0.05], xyz: [0, 0, 0.725]}
    frames:
      - {name: top, xyz: [0, 0, 0.75]}
obstacles:
  - name: pillar
    shapes:
      - cylinder: {radius: 0.1, length: 2}
        xyz: [0, 0, 1]
      - sphere: {radius: 0.2}
frames:
  - name: drop
    parent: table/top
    xyz: [0.3, 0, 0]
    rpy: [3.141592653589793, 0, 0]
  - name: home
task:
  - move: {frame: suction/tcp, to: box1/grip_top, motion: ptp, speed: 0.5, with: ur10e}
  - grip: box1
  - parallel:
      - move: {frame: box1/bottom, onto: drop, offset: {xyz: [0, 0, 0.01], rpy_deg: [0, 0, 90]}}
      - sequence:
          - wait: 0.5
          - move: {frame: jaws/tcp, onto: home, motion: circ, via: drop}
  - release: {object: box1, onto: drop}
  - grip: {gripper: jaws, object: box2, site: grip_px}
  - release: jaws_not_an_object
