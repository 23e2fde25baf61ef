# Universal Robots UR5e — built-in centric robot model.
# Sources:
#   [1] Universal Robots support article "DH Parameters for calculations of kinematics and
#       dynamics", universal-robots.com/articles/ur/application-installation/
#       dh-parameters-for-calculations-of-kinematics-and-dynamics/ (last modified 19 Jan 2022;
#       the older FAQ version 45257 says "valid for e-Series software 5.1.0"), table "UR5e".
#       (DH a, d, alpha, theta of joints 1-6; frame 6 is the tool flange.)
#   [2] Universal Robots, UR5e User Manual / technical specifications (e-Series, v5.8), as cited
#       by UR's own ROS 2 description, UniversalRobots/Universal_Robots_ROS2_Description,
#       config/ur5e/joint_limits.yaml. (Joint ranges +-360 deg, max joint speed 180 deg/s on all
#       joints.)
#   [3] Universal Robots support article "Max. joint torques" (retrieved 2020-06-16 per the
#       same joint_limits.yaml). (Effort: size-3 joints 150 Nm, size-1 wrist joints 28 Nm.)
#   [4] Universal Robots UR5e product datasheet / technical specifications. (Rated payload
#       5 kg, reach 850 mm; the datasheet PDF was not readable here, the values are the
#       well-known datasheet figures, also in the UR5e manual's specifications.)
# Values not published by the manufacturer are marked "chosen:" with the reasoning:
#   acceleration: chosen: pi rad/s^2 (180 deg/s^2) on every joint, the value UR's own ROS 2
#     description uses (its comment: "Acceleration limits are not publicly available, but
#     needed for Time Optimal Trajectory Generation"). Conservative: the controller can do more.
#   jerk: chosen: 10 x acceleration (full acceleration reached in 0.1 s); UR publishes no jerk
#     limit. Conservative smoothness bound for jerk-limited planners.
name: ur5e                  # lower-case id used by RobotModel::builtin("ur5e")
manufacturer: Universal Robots
model: UR5e
payload: 5.0                # [kg] rated payload [4]
reach: 0.850                # [m] [4]
# Collision geometry: capsules in the link frames (link i turns with joint i; its origin is on
# joint i's axis, its z along it). chosen: the upper arm and the forearm lie beside the DH
# segments, at 0.138 and 0.007 m along the shoulder's axis (the arm's shoulder offset and that
# less the elbow offset), with the shoulder, elbow and wrist housings as short capsules across;
# radii from the arm's outer dimensions, rounded up. Approximate, a cover of the real arm.
# Nothing reaches below the mounting face (z = 0 of the base): the base and shoulder capsules
# end 1 mm above it, so the arm stands on a pedestal flush with its base (a capsule has no flat
# bottom: the rim of the base's lowest 0.08 m is left uncovered, where only the pedestal can be).
collision_capsules:        # [m] {link: 0 base .. 6, from, to: [x, y, z] in the link frame, radius}
  - {link: 0, from: [0, 0, 0.076], to: [0, 0, 0.08], radius: 0.075}
  - {link: 1, from: [0, 0, 0.063], to: [0, 0, 0.1625], radius: 0.062}
  - {link: 1, from: [0, -0.076, 0.1625], to: [0, -0.153, 0.1625], radius: 0.062}
  - {link: 2, from: [0, 0, 0.138], to: [-0.425, 0, 0.138], radius: 0.048}
  - {link: 2, from: [-0.425, 0, 0.153], to: [-0.425, 0, 0.027], radius: 0.052}
  - {link: 3, from: [0, 0, 0.007], to: [-0.3922, 0, 0.007], radius: 0.04}
  - {link: 3, from: [-0.3922, 0, 0.007], to: [-0.3922, 0, 0.0953], radius: 0.038}
  - {link: 4, from: [0, 0, 0.0953], to: [0, 0, 0.1333], radius: 0.038}
  - {link: 4, from: [0, 0.0228, 0.1333], to: [0, -0.0228, 0.1333], radius: 0.038}
  - {link: 5, from: [0, 0, 0.0228], to: [0, 0, 0.0997], radius: 0.038}
  - {link: 6, from: [0, 0, 0.0228], to: [0, 0, 0.0616], radius: 0.038}
chain: dh                   # dh: X_prev,i = Rz(theta + q) Tz(d) Tx(a) Rx(alpha)   (classic)
                            # modified_dh: X_prev,i = Rx(alpha) Tx(a) Rz(theta + q) Tz(d)  (Craig)
joints:
  - name: shoulder_pan      # UR "Base"
    type: revolute
    a: 0.0                  # [1]
    alpha: 1.5707963267948966   # pi/2 = 90 deg [1]
    d: 0.1625               # [1]
    theta: 0.0              # [1]
    lower: -6.283185307179586   # -360 deg [2]
    upper: 6.283185307179586    # +360 deg [2]
    velocity: 3.141592653589793 # 180 deg/s [2]
    acceleration: 3.141592653589793  # chosen: see header
    jerk: 31.41592653589793     # chosen: see header
    effort: 150.0           # [Nm] [3]
  - name: shoulder_lift     # UR "Shoulder"
    type: revolute
    a: -0.425               # [1]
    alpha: 0.0              # [1]
    d: 0.0                  # [1]
    theta: 0.0              # [1]
    lower: -6.283185307179586   # -360 deg [2]
    upper: 6.283185307179586    # +360 deg [2]
    velocity: 3.141592653589793 # 180 deg/s [2]
    acceleration: 3.141592653589793  # chosen
    jerk: 31.41592653589793     # chosen
    effort: 150.0           # [Nm] [3]
  - name: elbow             # UR "Elbow"
    type: revolute
    a: -0.3922              # [1]
    alpha: 0.0              # [1]
    d: 0.0                  # [1]
    theta: 0.0              # [1]
    lower: -3.141592653589793   # -180 deg: [2] allows +-360 deg, but the arm folds onto itself
    upper: 3.141592653589793    # +180 deg   near +-180 deg, and UR's ROS config [2] stops it there
    velocity: 3.141592653589793 # 180 deg/s [2]
    acceleration: 3.141592653589793  # chosen
    jerk: 31.41592653589793     # chosen
    effort: 150.0           # [Nm] [3]
  - name: wrist_1           # UR "Wrist 1"
    type: revolute
    a: 0.0                  # [1]
    alpha: 1.5707963267948966   # pi/2 = 90 deg [1]
    d: 0.1333               # [1]
    theta: 0.0              # [1]
    lower: -6.283185307179586   # -360 deg [2]
    upper: 6.283185307179586    # +360 deg [2]
    velocity: 3.141592653589793 # 180 deg/s [2]
    acceleration: 3.141592653589793  # chosen
    jerk: 31.41592653589793     # chosen
    effort: 28.0            # [Nm] [3]
  - name: wrist_2           # UR "Wrist 2"
    type: revolute
    a: 0.0                  # [1]
    alpha: -1.5707963267948966  # -pi/2 = -90 deg [1]
    d: 0.0997               # [1]
    theta: 0.0              # [1]
    lower: -6.283185307179586   # -360 deg [2]
    upper: 6.283185307179586    # +360 deg [2]
    velocity: 3.141592653589793 # 180 deg/s [2]
    acceleration: 3.141592653589793  # chosen
    jerk: 31.41592653589793     # chosen
    effort: 28.0            # [Nm] [3]
  - name: wrist_3           # UR "Wrist 3"
    type: revolute
    a: 0.0                  # [1]
    alpha: 0.0              # [1]
    d: 0.0996               # [1]
    theta: 0.0              # [1]
    lower: -6.283185307179586   # -360 deg [2]
    upper: 6.283185307179586    # +360 deg [2]
    velocity: 3.141592653589793 # 180 deg/s [2]
    acceleration: 3.141592653589793  # chosen
    jerk: 31.41592653589793     # chosen
    effort: 28.0            # [Nm] [3]
flange:                     # UR's DH frame 6 is the tool flange [1]: identity
  xyz: [0.0, 0.0, 0.0]
  rpy: [0.0, 0.0, 0.0]
