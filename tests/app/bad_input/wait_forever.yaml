# A wait no run can make: refused, not a wait of one cycle.
scene: wait_forever
task:
  - wait: 1e300
