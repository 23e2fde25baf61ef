# A timeline obstacle put down where the held box1 is 0.3 s into the task: refused when it is
# applied, and the run fails naming the event, the obstacle, box1, the depth and the time.
scene: obstacle_in_box
description: One robot stacks box1 onto box2; a wall appears between the boxes while it moves.

collisions:
  policy: plan          # a collision on a PTP move is planned around
  line_detours: true    # and a blocked line becomes a detour that ends on the line
  detour_approach: 0.1  # [m] driven straight at the end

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

timeline:
  - {at: 0.3, add_obstacle: {name: post, pose: {xyz: [-0.42, -0.312, 0.424]}, shapes: [{box: [0.2, 0.2, 0.2]}]}}

task_file: ../../../scenes/tasks/stacking.yaml   # the task of scenes/stacking.yaml, unchanged
