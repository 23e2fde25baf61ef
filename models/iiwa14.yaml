# KUKA LBR iiwa 14 R820 — built-in centric robot model.
# Sources:
#   [1] KUKA Roboter GmbH, "LBR iiwa 7 R800, LBR iiwa 14 R820 Specification" (Spez LBR iiwa,
#       V5 of 20.01.2015 and later), section 4.3.2 "Axis data, LBR iiwa 14 R820". (Axis
#       speeds A1..A7, quoted with this section number in RobotLocomotion/drake
#       manipulation/kuka_iiwa/iiwa_constants.cc; ranges of motion A1..A7, the same in KUKA's
#       ROS 2 description kroshu/kuka_robot_descriptions lbr_iiwa14_r820_macro.xacro and in
#       lbr-stack/lbr_fri_ros2_stack urdf/iiwa14/joint_limits.yaml; rated payload 14 kg and
#       reach 820 mm, also the designation "14 R820".) The PDF itself was not readable here.
#   [2] KUKA brochure "KUKA Sensitive robotics_LBR iiwa", p. 30, third table (max. torque and
#       max. velocity per axis), as transcribed in RobotLocomotion/drake
#       manipulation/models/iiwa_description/README.md. (Effort A1..A7; velocities agree with [1].)
#   [3] Link lengths 360 / 420 / 400 / 126 mm (base-A2, A2-A4, A4-A6, A6-flange; KUKA's
#       dimension drawing in [1], not readable here): the joint origins of
#       lbr-stack/lbr_fri_ros2_stack lbr_description/urdf/iiwa14/iiwa14_description.xacro add
#       up to exactly these (checked: same flange pose as this DH chain to 4e-16), and the reach
#       820 mm = 420 + 400 (A2 to the wrist point A6). Beware: KUKA's ROS 2 description
#       (kroshu) lbr_iiwa14_r820_macro.xacro has 340 / 400 / 400 / 152 mm, i.e. the iiwa 7 R800
#       arm lengths with a media-flange height, not the 14 R820's.
#   [4] RobotLocomotion/drake manipulation/models/iiwa_description/urdf/
#       iiwa14_primitive_collision.urdf: the cylinders Drake uses as the iiwa 14's collision
#       geometry (radii of the base, the housings and the forearm; link collision below).
# Kinematics: classic DH written for this file from [1] and [3]: all a = 0, alpha alternating so that
# the joint axes alternate vertical / horizontal, every theta offset 0 (KUKA's zero: arm
# straight up). The sign of every alpha is chosen so that each joint turns the way KUKA's
# axis turns (A1, A3, A5, A7 about +z when upright; A2, A6 about +y; A4 about -y, as in [3]).
# The flange offset d7 = 0.126 m (A6 axis to flange face) is put into joint 7's d, so the last
# DH frame is the flange and `flange` is the identity. At q = 0 the flange is at z = 1.306 m
# with the base frame's orientation.
# Values not published by the manufacturer are marked "chosen:" with the reasoning:
#   acceleration: chosen: 2 x velocity [rad/s^2] per joint (full speed reached in 0.5 s).
#     KUKA publishes no joint acceleration limits for the iiwa; this is conservative (the
#     lbr_fri_ros2_stack MoveIt config uses 10 rad/s^2 on every joint, with a default scaling 0.1).
#   jerk: chosen: 10 x acceleration (full acceleration reached in 0.1 s); not published.
name: iiwa14                # lower-case id used by RobotModel::builtin("iiwa14")
manufacturer: KUKA
model: LBR iiwa 14 R820
payload: 14.0               # [kg] rated payload [1]
reach: 0.820                # [m] [1]
# Collision geometry: capsules in the link frames (link i turns with joint i; its origin on the
# axis, z along it: link 3 and 5 run up the upper arm and the forearm; 2 and 4 are the joint
# housings of A2 and A4, the arm leaving them along -y and +y; 6 is the wrist's, 7 the flange). Radii from [4]'s
# primitive collision cylinders (base 0.1, A1-A2 housings 0.101, A3-A4 0.092, forearm 0.07-0.08,
# wrist 0.075), lengths along the link lengths of [3]; chosen: where the housings sit along
# each link, by eye from the arm's outline. The base capsule lies 1 mm above the mounting face:
# nothing reaches below z = 0 of the base (a capsule has no flat bottom: the rim of the base's
# lowest 0.1 m is left uncovered, where only a pedestal can be). A cover, not measured.
collision_capsules:        # [m] {link: 0 base .. 7, from, to: [x, y, z] in the link frame, radius}
  - {link: 0, from: [-0.05, 0, 0.101], to: [0.02, 0, 0.101], radius: 0.1}
  - {link: 1, from: [0, -0.014, 0.2], to: [0, -0.014, 0.34], radius: 0.101}
  - {link: 2, from: [0, 0, 0], to: [0, -0.2, 0], radius: 0.101}
  - {link: 3, from: [0, 0, 0.2], to: [0, 0, 0.4], radius: 0.092}
  - {link: 4, from: [0, 0, 0], to: [0, 0.19, 0], radius: 0.092}
  - {link: 5, from: [0, 0, 0.2], to: [0, 0, 0.38], radius: 0.08}
  - {link: 6, from: [0, 0, -0.03], to: [0, 0, 0.03], radius: 0.075}
  - {link: 7, from: [0, 0, 0.03], to: [0, 0, 0.076], radius: 0.05}
chain: dh                   # dh: X_prev,i = Rz(theta + q) Tz(d) Tx(a) Rx(alpha)   (classic)
                            # modified_dh: X_prev,i = Rx(alpha) Tx(a) Rz(theta + q) Tz(d)  (Craig)
joints:
  - name: A1
    type: revolute
    a: 0.0
    alpha: -1.5707963267948966  # -90 deg
    d: 0.360                # [m] base mounting face to A2 axis [3]
    theta: 0.0
    lower: -2.9670597283903604  # -170 deg [1]
    upper: 2.9670597283903604   # +170 deg [1]
    velocity: 1.4835298641951802 # 85 deg/s [1]
    acceleration: 2.9670597283903604  # chosen: see header
    jerk: 29.670597283903604    # chosen: see header
    effort: 320.0           # [Nm] [2]
  - name: A2
    type: revolute
    a: 0.0
    alpha: 1.5707963267948966   # +90 deg
    d: 0.0
    theta: 0.0
    lower: -2.0943951023931953  # -120 deg [1]
    upper: 2.0943951023931953   # +120 deg [1]
    velocity: 1.4835298641951802 # 85 deg/s [1]
    acceleration: 2.9670597283903604  # chosen
    jerk: 29.670597283903604    # chosen
    effort: 320.0           # [Nm] [2]
  - name: A3
    type: revolute
    a: 0.0
    alpha: 1.5707963267948966   # +90 deg
    d: 0.420                # [m] A2 axis to A4 axis [3]
    theta: 0.0
    lower: -2.9670597283903604  # -170 deg [1]
    upper: 2.9670597283903604   # +170 deg [1]
    velocity: 1.7453292519943295 # 100 deg/s [1]
    acceleration: 3.490658503988659  # chosen
    jerk: 34.90658503988659     # chosen
    effort: 176.0           # [Nm] [2]
  - name: A4
    type: revolute
    a: 0.0
    alpha: -1.5707963267948966  # -90 deg
    d: 0.0
    theta: 0.0
    lower: -2.0943951023931953  # -120 deg [1]
    upper: 2.0943951023931953   # +120 deg [1]
    velocity: 1.3089969389957472 # 75 deg/s [1]
    acceleration: 2.6179938779914944  # chosen
    jerk: 26.179938779914945    # chosen
    effort: 176.0           # [Nm] [2]
  - name: A5
    type: revolute
    a: 0.0
    alpha: -1.5707963267948966  # -90 deg
    d: 0.400                # [m] A4 axis to A6 axis [3]
    theta: 0.0
    lower: -2.9670597283903604  # -170 deg [1]
    upper: 2.9670597283903604   # +170 deg [1]
    velocity: 2.2689280275926285 # 130 deg/s [1]
    acceleration: 4.537856055185257  # chosen
    jerk: 45.37856055185257     # chosen
    effort: 110.0           # [Nm] [2]
  - name: A6
    type: revolute
    a: 0.0
    alpha: 1.5707963267948966   # +90 deg
    d: 0.0
    theta: 0.0
    lower: -2.0943951023931953  # -120 deg [1]
    upper: 2.0943951023931953   # +120 deg [1]
    velocity: 2.356194490192345 # 135 deg/s [1]
    acceleration: 4.71238898038469   # chosen
    jerk: 47.12388980384689     # chosen
    effort: 40.0            # [Nm] [2]
  - name: A7
    type: revolute
    a: 0.0
    alpha: 0.0
    d: 0.126                # [m] A6 axis to flange face (flange offset d7, included here) [3]
    theta: 0.0
    lower: -3.0543261909900767  # -175 deg [1]
    upper: 3.0543261909900767   # +175 deg [1]
    velocity: 2.356194490192345 # 135 deg/s [1]
    acceleration: 4.71238898038469   # chosen
    jerk: 47.12388980384689     # chosen
    effort: 40.0            # [Nm] [2]
flange:                     # d7 is joint 7's d, so the last DH frame is the flange: identity
  xyz: [0.0, 0.0, 0.0]
  rpy: [0.0, 0.0, 0.0]
