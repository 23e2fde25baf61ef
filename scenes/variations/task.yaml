# The variation matrix's one task (docs/concepts.md, "Where the variations go"). It names
# boxes and frames only; every cell in this folder runs it unchanged:
#   centric run scenes/variations/<cell>.yaml
description: box1 onto box2 and box3 onto box4, at the same time where there are robots for both.
task:
  - parallel:
      - move: {frame: box1/bottom, onto: box2/top}
      - move: {frame: box3/bottom, onto: box4/top}
