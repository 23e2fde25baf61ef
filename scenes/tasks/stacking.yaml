# The paper's Listing 4: box1's bottom onto box2's top, let go there, the gripper backs off.
# It names no robot and no path: scenes/stacking.yaml runs it in the open cell of Fig. 1,
# scenes/obstacle.yaml with a wall between the boxes (the line is then a detour).
description: box1 onto box2, released there; the gripper backs off.
task:
  - move: {frame: box1/bottom, onto: box2/top}            # Listing 4
  - release: {object: box1, onto: box2}
  - move: {frame: gripper/tcp, to: box1/grip_top, offset: {xyz: [0, 0, -0.15]}}
