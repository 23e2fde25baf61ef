# Universal Robots UR10e — built-in centric robot model.
# Sources:
#   [1] Universal Robots support article "DH Parameters for calculations of kinematics and
#       dynamics", universal-robots.com/articles/ur/application-installation/
#       dh-parameters-for-calculations-of-kinematics-and-dynamics/ (last modified 19 Jan 2022;
#       the older FAQ version 45257 says "valid for e-Series software 5.1.0"), table "UR10e".
#       (DH a, d, alpha, theta of joints 1-6; frame 6 is the tool flange.)
#   [2] Universal Robots, UR10e User Manual / technical specifications (e-Series, v5.8), as cited
#       by UR's own ROS 2 description, UniversalRobots/Universal_Robots_ROS2_Description,
#       config/ur10e/joint_limits.yaml. (Joint ranges +-360 deg; max joint speed base and
#       shoulder 120 deg/s, elbow and wrists 180 deg/s.)
#   [3] Universal Robots support article "Max. joint torques" (retrieved 2020-06-16 per the
#       same joint_limits.yaml). (Effort: size-4 joints 330 Nm, size-3 150 Nm, size-2 56 Nm.)
#   [4] Universal Robots, UR10e manual (PolyScope 5/10 online manual, "Maximum Payload"):
#       "UR10e 10 kg / 12.5 kg" - 12.5 kg for arms whose label says so (newer production,
#       the current datasheet value); older UR10e arms are rated 10 kg. Same page and datasheet:
#       reach (workspace) 1300 mm.
# Values not published by the manufacturer are marked "chosen:" with the reasoning:
#   acceleration: chosen: pi rad/s^2 (180 deg/s^2) on every joint, the value UR's own ROS 2
#     description uses for the e-Series (acceleration limits "are not publicly available").
#     Conservative: the controller can do more.
#   jerk: chosen: 10 x acceleration (full acceleration reached in 0.1 s); UR publishes no jerk
#     limit.
name: ur10e                 # lower-case id used by RobotModel::builtin("ur10e")
manufacturer: Universal Robots
model: UR10e
payload: 12.5               # [kg] rated payload [4] (10.0 on older arms, check the arm's label)
reach: 1.300                # [m] [4]
# Collision geometry: capsules in the link frames (link i turns with joint i; its origin is on
# joint i's axis, its z along it). chosen: the upper arm and the forearm lie beside the DH
# segments, at 0.176 and 0.039 m along the shoulder's axis (the arm's shoulder offset and that
# less the elbow offset), with the shoulder, elbow and wrist housings as short capsules across;
# radii from the arm's outer dimensions, rounded up. Approximate, a cover of the real arm.
# Nothing reaches below the mounting face (z = 0 of the base): the base and shoulder capsules
# end 1 mm above it, so the arm stands on a pedestal flush with its base (a capsule has no flat
# bottom: the rim of the base's lowest 0.1 m is left uncovered, where only the pedestal can be).
collision_capsules:        # [m] {link: 0 base .. 6, from, to: [x, y, z] in the link frame, radius}
  - {link: 0, from: [0, 0, 0.096], to: [0, 0, 0.1], radius: 0.095}
  - {link: 1, from: [0, 0, 0.076], to: [0, 0, 0.1807], radius: 0.075}
  - {link: 1, from: [0, -0.101, 0.1807], to: [0, -0.191, 0.1807], radius: 0.075}
  - {link: 2, from: [0, 0, 0.176], to: [-0.6127, 0, 0.176], radius: 0.06}
  - {link: 2, from: [-0.6127, 0, 0.191], to: [-0.6127, 0, 0.059], radius: 0.065}
  - {link: 3, from: [0, 0, 0.039], to: [-0.5716, 0, 0.039], radius: 0.05}
  - {link: 3, from: [-0.5716, 0, 0.039], to: [-0.5716, 0, 0.1271], radius: 0.047}
  - {link: 4, from: [0, 0, 0.1271], to: [0, 0, 0.1741], radius: 0.047}
  - {link: 4, from: [0, 0.0282, 0.1741], to: [0, -0.0282, 0.1741], radius: 0.047}
  - {link: 5, from: [0, 0, 0.0282], to: [0, 0, 0.1198], radius: 0.047}
  - {link: 6, from: [0, 0, 0.0282], to: [0, 0, 0.06955], radius: 0.047}
chain: dh                   # dh: X_prev,i = Rz(theta + q) Tz(d) Tx(a) Rx(alpha)   (classic)
                            # modified_dh: X_prev,i = Rx(alpha) Tx(a) Rz(theta + q) Tz(d)  (Craig)
joints:
  - name: shoulder_pan      # UR "Base"
    type: revolute
    a: 0.0                  # [1]
    alpha: 1.5707963267948966   # pi/2 = 90 deg [1]
    d: 0.1807               # [1]
    theta: 0.0              # [1]
    lower: -6.283185307179586   # -360 deg [2]
    upper: 6.283185307179586    # +360 deg [2]
    velocity: 2.0943951023931953 # 120 deg/s [2]
    acceleration: 3.141592653589793  # chosen: see header
    jerk: 31.41592653589793     # chosen: see header
    effort: 330.0           # [Nm] [3]
  - name: shoulder_lift     # UR "Shoulder"
    type: revolute
    a: -0.6127              # [1]
    alpha: 0.0              # [1]
    d: 0.0                  # [1]
    theta: 0.0              # [1]
    lower: -6.283185307179586   # -360 deg [2]
    upper: 6.283185307179586    # +360 deg [2]
    velocity: 2.0943951023931953 # 120 deg/s [2]
    acceleration: 3.141592653589793  # chosen
    jerk: 31.41592653589793     # chosen
    effort: 330.0           # [Nm] [3]
  - name: elbow             # UR "Elbow"
    type: revolute
    a: -0.57155             # [1]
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
    d: 0.17415              # [1]
    theta: 0.0              # [1]
    lower: -6.283185307179586   # -360 deg [2]
    upper: 6.283185307179586    # +360 deg [2]
    velocity: 3.141592653589793 # 180 deg/s [2]
    acceleration: 3.141592653589793  # chosen
    jerk: 31.41592653589793     # chosen
    effort: 56.0            # [Nm] [3]
  - name: wrist_2           # UR "Wrist 2"
    type: revolute
    a: 0.0                  # [1]
    alpha: -1.5707963267948966  # -pi/2 = -90 deg [1]
    d: 0.11985              # [1]
    theta: 0.0              # [1]
    lower: -6.283185307179586   # -360 deg [2]
    upper: 6.283185307179586    # +360 deg [2]
    velocity: 3.141592653589793 # 180 deg/s [2]
    acceleration: 3.141592653589793  # chosen
    jerk: 31.41592653589793     # chosen
    effort: 56.0            # [Nm] [3]
  - name: wrist_3           # UR "Wrist 3"
    type: revolute
    a: 0.0                  # [1]
    alpha: 0.0              # [1]
    d: 0.11655              # [1] (the stored copy of [1] was cut off before this cell; 0.11655 is
                            #      the value every reproduction of UR's table gives)
    theta: 0.0              # [1]
    lower: -6.283185307179586   # -360 deg [2]
    upper: 6.283185307179586    # +360 deg [2]
    velocity: 3.141592653589793 # 180 deg/s [2]
    acceleration: 3.141592653589793  # chosen
    jerk: 31.41592653589793     # chosen
    effort: 56.0            # [Nm] [3]
flange:                     # UR's DH frame 6 is the tool flange [1]: identity
  xyz: [0.0, 0.0, 0.0]
  rpy: [0.0, 0.0, 0.0]
