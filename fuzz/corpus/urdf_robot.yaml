robots:
  - name: arm
    urdf: ../models/arm.urdf
    base: {parent: table/top, xyz: [0, 0, 0.1], rpy_deg: [0, 0, 180]}
    joints: [0, 0.5, -0.5, 1e-3, -2.5e+0, 0]
description: "quoted, with: colons"
