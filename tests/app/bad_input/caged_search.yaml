# A search that cannot succeed: box1 hangs from the gripper inside a closed cage whose lid has a
# hole only the gripper fits through; box2 stands outside. The PTP onto box2 is planned around
# the cage for up to a minute (no budget of checks that would end it sooner): a signal must end
# the search, not wait for it.
scene: caged_search
description: box1 held inside a cage it cannot leave; planning the way out never ends by itself.

collisions:
  policy: plan
  planning_time: 60
  planning_checks: 1000000000

robots:
  - name: ur10e
    model: ur10e
    joints: [0.3, -1.9, 1.9, -1.57, -1.5707963267948966, 0.0]   # tool pointing down

grippers:
  - name: gripper
    kind: vacuum
    mount: ur10e
    io: {output: 1, input: 1}   # a program sets output 1 to grip; input 1 reads set once it holds
    tcp: {xyz: [0, 0, 0.12]}
    mass: 0.8
    size: [0.1, 0.1, 0.12]
    max_payload: 8
    grip_force: 300

workpieces:
  - name: box1
    size: [0.3, 0.3, 0.2]
    mass: 2.5
    held_by: {gripper: gripper, site: grip_top}
  - name: box2
    size: [0.4, 0.3, 0.3]
    mass: 4.0
    pose: {xyz: [0.7, -0.35, 0.15], rpy: [0, 0, 0.4]}

obstacles:
  - name: cage
    pose: {xyz: [-0.42, -0.312, 0]}
    shapes:
        - {box: [0.54, 0.54, 0.02], xyz: [0.000, 0.000, 0.290]}
        - {box: [0.02, 0.54, 0.27], xyz: [-0.260, 0.000, 0.425]}
        - {box: [0.02, 0.54, 0.27], xyz: [0.260, 0.000, 0.425]}
        - {box: [0.5, 0.02, 0.27], xyz: [0.000, -0.260, 0.425]}
        - {box: [0.5, 0.02, 0.27], xyz: [0.000, 0.260, 0.425]}
        - {box: [0.18, 0.54, 0.01], xyz: [-0.180, 0.000, 0.555]}
        - {box: [0.18, 0.54, 0.01], xyz: [0.180, 0.000, 0.555]}
        - {box: [0.18, 0.18, 0.01], xyz: [0.000, -0.180, 0.555]}
        - {box: [0.18, 0.18, 0.01], xyz: [0.000, 0.180, 0.555]}

task:
  - move: {frame: box1/bottom, onto: box2/top, motion: ptp}
