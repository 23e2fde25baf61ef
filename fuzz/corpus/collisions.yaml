scene: fuzz-collisions
collisions:
  policy: plan
  line_detours: true
  detour_approach: 0.1
  clearance: 0.01
  max_move: 0.005
  planning_time: 0.5
  planning_checks: 4000
robots:
  - {name: r, model: ur10e}
obstacles:
  - name: wall
    pose: {xyz: [0.4, 0, 0.3]}
    shapes:
      - box: [0.04, 0.9, 0.6]
task:
  - move: {frame: r/flange, to: wall, offset: {xyz: [0, 0, 0.5]}}
