# scenes/stacking.yaml with its robot's joints named as Universal Robots' ROS 2 driver names
# them, so that a joint_trajectory_controller of that driver takes centric's trajectories.
scene: ur-driver-names

robots:
  - name: ur10e
    model: ur10e
    joints: [0.3, -1.9, 1.9, -1.57, -1.5707963267948966, 0.0]
    joint_names: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]

grippers:
  - {name: gripper, kind: vacuum, mount: ur10e, io: {output: 1, input: 1}, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8,
     size: [0.1, 0.1, 0.12], max_payload: 8, grip_force: 300}

workpieces:
  - {name: box1, size: [0.3, 0.3, 0.2], mass: 2.5, held_by: {gripper: gripper, site: grip_top}}
  - {name: box2, size: [0.4, 0.3, 0.3], mass: 4.0, pose: {xyz: [0.7, -0.35, 0.15], rpy: [0, 0, 0.4]}}

task_file: ../../../scenes/tasks/stacking.yaml
