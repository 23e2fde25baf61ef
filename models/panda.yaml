# Franka Emika Panda — built-in centric robot model.
# Sources:
#   [1] Franka Emika, Franka Control Interface (FCI) documentation, "Robot and interface
#       specifications" (frankaemika.github.io/docs/control_parameters.html; source
#       frankaemika/docs source/control_parameters.rst), section "Denavit-Hartenberg
#       parameters": table for joints 1-7 plus "Flange" (a, d, alpha, theta), "derived
#       following Craig's convention" (modified DH).
#   [2] Same document, section "Limits for Panda" (source file
#       source/control-parameters-joint-panda.csv): q_min, q_max, qdot_max, qddot_max,
#       qdddot_max, tau_j_max per joint. (All position, velocity, acceleration, jerk and torque
#       limits below. The same position/velocity/torque values are in
#       frankaemika/franka_ros franka_description/robots/panda/joint_limits.yaml.)
#   [3] Franka Emika Panda product datasheet. (Rated payload 3 kg, maximum reach 855 mm. The
#       datasheet PDF was not readable here; secondary descriptions quote 855 mm, a few 850 mm.)
#   [4] Franka's ROS description, frankaemika/franka_ros franka_description/robots/
#       panda_arm.xacro: the `self_collision_geometries` capsules of panda_link0..7 (the
#       volumes Franka's own software keeps apart). (Link collision capsules below.)
# Everything below is published; nothing is "chosen" (the collision capsules' shifts off the
# mounting face are said where they are).
# The flange row of [1] (d = 0.107 m) is the `flange` transform. The Franka Hand offset that
# Franka's docs also give (0.1034 m, rotated -45 deg about z) is NOT included: the gripper is a
# separate tool. At q = 0 the flange is at (0.088, 0, 0.926) m, z pointing down.
name: panda                 # lower-case id used by RobotModel::builtin("panda")
manufacturer: Franka Emika
model: Panda
payload: 3.0                # [kg] rated payload [3]
reach: 0.855                # [m] [3]
# Collision geometry: capsules in the link frames, which are Franka's own link frames
# (panda_link0..7 of franka_description: the modified DH frames of [1]). Every capsule is one
# of Franka's self-collision capsules [4] (centre, axis, length and radius as published, without
# their safety margin), except where it reached below the mounting face: link 0's lies 1 mm
# higher and link 1's lower end is raised to 1 mm above z = 0 of the base (Franka's went 0.06 m
# below it), so the arm stands on a pedestal flush with its base. Link 7's second capsule is
# turned by the 45 deg Franka puts on that link's self-collision frame.
collision_capsules:        # [m] {link: 0 base .. 7, from, to: [x, y, z] in the link frame, radius}
  - {link: 0, from: [-0.09, 0, 0.061], to: [-0.06, 0, 0.061], radius: 0.06}
  - {link: 1, from: [0, 0, -0.272], to: [0, 0, -0.05], radius: 0.06}
  - {link: 2, from: [0, 0, -0.06], to: [0, 0, 0.06], radius: 0.06}
  - {link: 3, from: [0, 0, -0.22], to: [0, 0, -0.07], radius: 0.06}
  - {link: 4, from: [0, 0, -0.06], to: [0, 0, 0.06], radius: 0.06}
  - {link: 5, from: [0, 0, -0.31], to: [0, 0, -0.21], radius: 0.06}
  - {link: 5, from: [0, 0.08, -0.2], to: [0, 0.08, -0.06], radius: 0.025}
  - {link: 6, from: [0, 0, -0.07], to: [0, 0, 0.01], radius: 0.05}
  - {link: 7, from: [0, 0, -0.06], to: [0, 0, 0.08], radius: 0.04}
  - {link: 7, from: [0.038891, 0.038891, 0.082], to: [0.045962, 0.045962, 0.082], radius: 0.03}
chain: modified_dh          # dh: X_prev,i = Rz(theta + q) Tz(d) Tx(a) Rx(alpha)   (classic)
                            # modified_dh: X_prev,i = Rx(alpha) Tx(a) Rz(theta + q) Tz(d)  (Craig)
joints:
  - name: joint1
    type: revolute
    a: 0.0                  # [1]
    alpha: 0.0              # [1]
    d: 0.333                # [1]
    theta: 0.0              # [1]
    lower: -2.8973          # [rad] (-166.0 deg) [2]
    upper: 2.8973           # [rad] (+166.0 deg) [2]
    velocity: 2.1750        # [rad/s] (124.6 deg/s) [2]
    acceleration: 15.0      # [rad/s^2] [2]
    jerk: 7500.0            # [rad/s^3] [2]
    effort: 87.0            # [Nm] [2]
  - name: joint2
    type: revolute
    a: 0.0                  # [1]
    alpha: -1.5707963267948966  # -pi/2 = -90 deg [1]
    d: 0.0                  # [1]
    theta: 0.0              # [1]
    lower: -1.7628          # [rad] (-101.0 deg) [2]
    upper: 1.7628           # [rad] (+101.0 deg) [2]
    velocity: 2.1750        # [rad/s] (124.6 deg/s) [2]
    acceleration: 7.5       # [rad/s^2] [2]
    jerk: 3750.0            # [rad/s^3] [2]
    effort: 87.0            # [Nm] [2]
  - name: joint3
    type: revolute
    a: 0.0                  # [1]
    alpha: 1.5707963267948966   # pi/2 = 90 deg [1]
    d: 0.316                # [1]
    theta: 0.0              # [1]
    lower: -2.8973          # [rad] (-166.0 deg) [2]
    upper: 2.8973           # [rad] (+166.0 deg) [2]
    velocity: 2.1750        # [rad/s] (124.6 deg/s) [2]
    acceleration: 10.0      # [rad/s^2] [2]
    jerk: 5000.0            # [rad/s^3] [2]
    effort: 87.0            # [Nm] [2]
  - name: joint4
    type: revolute
    a: 0.0825               # [1]
    alpha: 1.5707963267948966   # pi/2 = 90 deg [1]
    d: 0.0                  # [1]
    theta: 0.0              # [1]
    lower: -3.0718          # [rad] (-176.0 deg) [2]
    upper: -0.0698          # [rad] (-4.0 deg) [2]
    velocity: 2.1750        # [rad/s] (124.6 deg/s) [2]
    acceleration: 12.5      # [rad/s^2] [2]
    jerk: 6250.0            # [rad/s^3] [2]
    effort: 87.0            # [Nm] [2]
  - name: joint5
    type: revolute
    a: -0.0825              # [1]
    alpha: -1.5707963267948966  # -pi/2 = -90 deg [1]
    d: 0.384                # [1]
    theta: 0.0              # [1]
    lower: -2.8973          # [rad] (-166.0 deg) [2]
    upper: 2.8973           # [rad] (+166.0 deg) [2]
    velocity: 2.6100        # [rad/s] (149.5 deg/s) [2]
    acceleration: 15.0      # [rad/s^2] [2]
    jerk: 7500.0            # [rad/s^3] [2]
    effort: 12.0            # [Nm] [2]
  - name: joint6
    type: revolute
    a: 0.0                  # [1]
    alpha: 1.5707963267948966   # pi/2 = 90 deg [1]
    d: 0.0                  # [1]
    theta: 0.0              # [1]
    lower: -0.0175          # [rad] (-1.0 deg) [2]
    upper: 3.7525           # [rad] (+215.0 deg) [2]
    velocity: 2.6100        # [rad/s] (149.5 deg/s) [2]
    acceleration: 20.0      # [rad/s^2] [2]
    jerk: 10000.0           # [rad/s^3] [2]
    effort: 12.0            # [Nm] [2]
  - name: joint7
    type: revolute
    a: 0.088                # [1]
    alpha: 1.5707963267948966   # pi/2 = 90 deg [1]
    d: 0.0                  # [1]
    theta: 0.0              # [1]
    lower: -2.8973          # [rad] (-166.0 deg) [2]
    upper: 2.8973           # [rad] (+166.0 deg) [2]
    velocity: 2.6100        # [rad/s] (149.5 deg/s) [2]
    acceleration: 20.0      # [rad/s^2] [2]
    jerk: 10000.0           # [rad/s^3] [2]
    effort: 12.0            # [Nm] [2]
flange:                     # Franka's "Flange" row [1]: a = 0, d = 0.107, alpha = 0, theta = 0
  xyz: [0.0, 0.0, 0.107]
  rpy: [0.0, 0.0, 0.0]
