# A device named as the robot's URDF: refused unread.
robots:
  - {name: r, urdf: /dev/zero}
