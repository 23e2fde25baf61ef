# KUKA KR 210 R2700-2 (KR QUANTEC) — built-in centric robot model.
# Heavy 6-axis arm with ortho-parallel base and spherical wrist (handling / palletizing class).
# Sources:
#   [1] KUKA's ROS 2 robot descriptions, kroshu/kuka_robot_descriptions (maintained by KUKA's
#       ROS team), kuka_quantec_support/urdf/kr210_r2700_2_macro.xacro. Its README table "What
#       data is verified?" marks kr210_r2700_2 transformations, joint position limits, joint
#       velocity limits and joint effort limits as verified. (All dimensions, ranges of motion,
#       speeds and efforts below.) KUKA's printed dimension drawing / "Spez KR QUANTEC" data
#       sheet could not be retrieved here; these are KUKA's own machine-readable numbers.
#       Dimensions (mm): A1 axis to A2 axis horizontally 330, A2 height above the base (ROBROOT)
#       645, A2-A3 1150, A3-A4 offset 115 (A4 above A3 at the zero pose), A3 to wrist point
#       along A4 1220, wrist point to flange 215.
#   [2] Same repository, kuka_quantec_support/config/kr210_r2700_2_joint_limits.yaml.
#       (Acceleration limits; the README says they are "calculated from the worst-case ramp-up
#       time to reach maximum velocity", i.e. conservative full-load values, not data-sheet
#       figures.)
#   [3] M. Brandstoetter, A. Angerer, M. Hofbaur, "An analytical solution of the inverse
#       kinematics problem of industrial serial manipulators with an ortho-parallel basis and a
#       spherical wrist", Austrian Robotics Workshop 2014. (Meaning of a1, a2, b, c1..c4 and the
#       forward-kinematics formula used to check the opw block against the DH chain.)
#   [4] Product designation: "KR 210" = 210 kg rated payload, "R2700" = 2700 mm reach class.
#
# JOINT CONVENTION: the joint values are KUKA's A1..A6 (same zero, same positive direction).
# KUKA's A1 turns clockwise seen from above (about -z of ROBROOT); the DH row of A1 says so
# with `direction: -1` (the joint turns by -q about the DH z axis).
# Zero pose (all q = 0, KUKA's mechanical zero): upper arm and forearm stretched horizontally
# forward along +x; wrist point at (2.700, 0, 0.760) m, flange at (2.915, 0, 0.760) m.
# (KUKA's usual HOME is q = [0, -90, +90, 0, 0, 0] deg.)
# Flange frame: origin at the flange face centre, z normal to the flange pointing out of the
# robot, at the zero pose x pointing down and y along +y. This is the OPW end frame of [3] and
# the `tool0` frame of [1]; the x-out-of-flange frame `flange` of [1] (KUKA style) is this
# frame rotated by Ry(-90 deg).
# Classic DH written for this file from [1]: every alpha sign is chosen so that the DH z axes
# point along KUKA's positive axis directions (A4 and A6 point back towards the robot, hence
# the negative d4, d6 and the Ry(180 deg) flange).
# Values not published by the manufacturer are marked "chosen:" with the reasoning:
#   jerk: chosen: 10 x acceleration (full acceleration reached in 0.1 s); KUKA publishes no
#     jerk limits.
name: kr210_r2700_2         # lower-case id used by RobotModel::builtin("kr210_r2700_2")
manufacturer: KUKA
model: KR 210 R2700-2
payload: 210.0              # [kg] rated payload [4]
reach: 2.700                # [m] nominal, from the designation [4]. The data sheet's "maximum
                            # reach" could not be retrieved here. Geometry [1]: A1 axis to wrist
                            # point, arm stretched, 0.330 + 1.150 + hypot(1.220, 0.115) = 2.7054 m.
# Collision geometry: capsules in the link frames (link i turns with joint i; its origin on the
# axis, z along it). At the zero pose: link 1 (the rotating column) carries A2 at (0.330, 0,
# 0.645) with A2's axis along y; link 2 (the link arm) runs along its x to A3; link 3 (the arm
# housing at A3, with the wrist motors behind it) has A4 0.115 above A3, i.e. at -y; link 4
# (the forearm) runs along its -z from there 1.220 m to the wrist point; link 5 is the A5
# housing at the wrist point (axis along its z); link 6 the A6 flange, along its -z to the
# flange face at -0.215 (its capsule ends there). Lengths and joint positions are KUKA's [1]; chosen: the radii and
# where the housings sit, estimated from the arm's outline as KUKA draws the KR QUANTEC (a base
# frame about 0.75 m across, a column about 0.65 m across, a link arm about 0.35 m deep, a
# forearm tube narrowing from about 0.34 to 0.26 m, a wrist about 0.24 m across), rounded up.
# The base's capsules end 1 mm above the mounting face: nothing reaches below z = 0 of the base
# (a capsule has no flat bottom: the rim of the base frame's lowest 0.2 m is left uncovered,
# where only the foundation can be). A cover, not measured; the old cover along the chain's
# segments had a 0.15 m forearm and a 0.12 m wrist sphere.
collision_capsules:        # [m] {link: 0 base .. 6, from, to: [x, y, z] in the link frame, radius}
  - {link: 0, from: [-0.175, 0, 0.201], to: [0.175, 0, 0.201], radius: 0.2}
  - {link: 0, from: [0, -0.175, 0.201], to: [0, 0.175, 0.201], radius: 0.2}
  - {link: 1, from: [0, 0, 0.331], to: [0, 0, 0.45], radius: 0.33}
  - {link: 1, from: [0.33, -0.25, 0.645], to: [0.33, 0.25, 0.645], radius: 0.22}
  - {link: 2, from: [0, 0, 0], to: [1.15, 0, 0], radius: 0.175}
  - {link: 3, from: [-0.3, -0.115, 0], to: [0.25, -0.115, 0], radius: 0.2}
  - {link: 3, from: [0, 0, -0.15], to: [0, 0, 0.15], radius: 0.18}
  - {link: 4, from: [0, 0, -0.25], to: [0, 0, -0.75], radius: 0.17}
  - {link: 4, from: [0, 0, -0.75], to: [0, 0, -1.05], radius: 0.13}
  - {link: 5, from: [0, 0, -0.04], to: [0, 0, 0.04], radius: 0.12}
  - {link: 6, from: [0, 0, -0.06], to: [0, 0, -0.115], radius: 0.1}
chain: dh                   # dh: X_prev,i = Rz(theta + q) Tz(d) Tx(a) Rx(alpha)   (classic)
                            # modified_dh: X_prev,i = Rx(alpha) Tx(a) Rz(theta + q) Tz(d)  (Craig)
joints:
  - name: A1                # turns about -z: see JOINT CONVENTION above
    type: revolute
    direction: -1
    a: 0.330                # [1]
    alpha: -1.5707963267948966  # -90 deg
    d: 0.645                # [1]
    theta: 0.0
    lower: -3.2288591161895095  # -185 deg [1]
    upper: 3.2288591161895095   # +185 deg [1]
    velocity: 2.0384        # [rad/s] (116.8 deg/s) [1]
    acceleration: 1.98271   # [rad/s^2] [2]
    jerk: 19.8271           # chosen: see header
    effort: 7290.0          # [Nm] [1]
  - name: A2
    type: revolute
    a: 1.150                # [1]
    alpha: 0.0
    d: 0.0
    theta: 0.0
    lower: -2.443460952792061   # -140 deg [1]
    upper: -0.08726646259971647 # -5 deg [1]
    velocity: 1.9451        # [rad/s] (111.4 deg/s) [1]
    acceleration: 1.26288   # [rad/s^2] [2]
    jerk: 12.6288           # chosen
    effort: 8910.0          # [Nm] [1]
  - name: A3
    type: revolute
    a: 0.115                # [1] A3-A4 offset
    alpha: 1.5707963267948966   # +90 deg
    d: 0.0
    theta: -1.5707963267948966  # -90 deg: DH x3 points up along the offset at KUKA's zero
    lower: -2.0943951023931953  # -120 deg [1]
    upper: 2.9321531433504737   # +168 deg [1]
    velocity: 1.9547687622336491 # 112 deg/s [1]
    acceleration: 2.56508   # [rad/s^2] [2]
    jerk: 25.6508           # chosen
    effort: 6988.84717      # [Nm] [1]
  - name: A4
    type: revolute
    a: 0.0
    alpha: -1.5707963267948966  # -90 deg
    d: -1.220               # [1] A3-wrist distance along A4; negative because KUKA's A4 axis points back
    theta: 0.0
    lower: -6.1086523819801535  # -350 deg [1]
    upper: 6.1086523819801535   # +350 deg [1]
    velocity: 3.12413936106985  # 179 deg/s [1]
    acceleration: 7.03857   # [rad/s^2] [2]
    jerk: 70.3857           # chosen
    effort: 2274.29199      # [Nm] [1]
  - name: A5
    type: revolute
    a: 0.0
    alpha: 1.5707963267948966   # +90 deg
    d: 0.0
    theta: 0.0
    lower: -2.181661564992912   # -125 deg [1]
    upper: 2.181661564992912    # +125 deg [1]
    velocity: 3.001966313430247 # 172 deg/s [1]
    acceleration: 1.76397   # [rad/s^2] [2]
    jerk: 17.6397           # chosen
    effort: 1398.30298      # [Nm] [1]
  - name: A6
    type: revolute
    a: 0.0
    alpha: 0.0
    d: -0.215               # [1] wrist point to flange; negative because KUKA's A6 axis points back
    theta: 0.0
    lower: -6.1086523819801535  # -350 deg [1]
    upper: 6.1086523819801535   # +350 deg [1]
    velocity: 3.839724354387525 # 220 deg/s [1]
    acceleration: 1.87268   # [rad/s^2] [2]
    jerk: 18.7268           # chosen
    effort: 781.554626      # [Nm] [1]
flange:                     # last DH frame (z6 = A6 axis, pointing into the wrist) to the flange
  xyz: [0.0, 0.0, 0.0]      # frame (z out of the flange): Ry(180 deg)
  rpy: [0.0, 3.141592653589793, 0.0]
opw:                        # [3], dimensions from [1]. Map from this file's q to the paper's
                            # angles theta (zero: arm upright), as in ROS-Industrial's
                            # opw_kinematics parameter sets and centric's robot_model.hpp:
                            #   theta_i = sign_corrections_i * q_i - offsets_i
                            #   q_i     = sign_corrections_i * (theta_i + offsets_i)
                            # The paper's end frame is exactly `flange` above (checked, see
                            # models/README.md): no extra flange transform is needed.
  a1: 0.330                 # [m] A1 axis to A2 axis, horizontal
  a2: -0.115                # [m] A3-A4 offset; negative: A4 lies above A3 at the zero pose
  b: 0.0                    # [m] no lateral offset
  c1: 0.645                 # [m] base to A2 axis, vertical
  c2: 1.150                 # [m] A2 to A3
  c3: 1.220                 # [m] A3 to wrist point, along A4
  c4: 0.215                 # [m] wrist point to flange
  offsets: [0.0, -1.5707963267948966, 0.0, 0.0, 0.0, 0.0]   # -90 deg on A2: theta2 = q2 + 90 deg
                            # (A2 = -90 deg is upright, the paper's theta2 = 0)
  sign_corrections: [-1, 1, 1, -1, 1, -1]  # A1, A4, A6 turn against the paper's axes: the set
                            # ROS-Industrial's KUKA OPW files use (e.g. KR 6 R700 sixx).
