grippers:
  - {name: tool, mount: r, mass: 0.4, mesh: {file: ../models/fixtures/stand.stl, scale: [0.2, 0.2, 1]}}
  - {name: g, kind: parallel_jaw, mount: r, mount_pose: {rpy: [0, 0, 1]}, tcp: {xyz: [0, 0, 0.2]}, mass: 1, size: [0.1, 0.1, 0.1], max_payload: 5, grip_force: 100, stroke: 0.05, actuation_time: 0.2}
workpieces:
  - name: box1
    size: [0.2, 0.2, 0.2]
    mass: 1
    held_by: {gripper: g, site: grip_top}
    frames:
      - {name: handle, xyz: [0, 0, 0.1]}
      - {name: tip, parent: handle, rpy: [3.14, 0, 0]}
  - name: can1
    cylinder: {radius: 0.04, length: 0.12}
    mass: 0.4
    pose: {parent: table, xyz: [0, 0, 0.085]}
    frames:
      - {name: label, parent: grip_side_90}
    grips:
      - {name: grip_rim, parent: top, xyz: [0.03, 0, 0], rpy_deg: [180, 0, 0], tools: vacuum}
      - {name: grip_jaws, parent: label, tools: [parallel_jaw, vacuum], jaw_width: 0.08}
  - name: crate
    size: [1.2, 0.4, 0.3]
    mass: 30
    pose: {xyz: [0, 2, 0.15]}
    derived_grips: false
    grips:
      - {name: grip_top_px, parent: top, xyz: [0.3, 0, 0], rpy: [3.141592653589793, 0, 0], tools: vacuum}
  - name: part1
    mesh: {file: ../models/parts/flanged_hex.obj, scale: [1, 1, 0.5]}
    mass: 0.2
    pose: {parent: table, xyz: [0.2, 0, 0.025]}
    frames:
      - {name: mark, parent: top}
fixtures:
  - name: table
    pose: {parent: world, xyz: [1, 0, 0], rpy_deg: [0, 0, 45]}
    shapes:
      - {box: [1, 1, 0.05]}
      - cylinder: {radius: 0.05, length: 0.7}
        xyz: [0.4, 0.4, -0.35]
      - {mesh: {file: ../models/fixtures/stand.stl, scale: 0.5}, xyz: [0, 0, 0.025]}
obstacles:
  - name: ball
    shapes: [{sphere: {radius: 0.3}}, {mesh: {file: rock.dae, scale: [1, 2, 3]}, rpy: [0, 0, 1]}]
frames:
  - {name: drop, parent: table, xyz: [0, 0, 0.5]}
control: {cycle: 0.004, following_error_limit: 0.05}
