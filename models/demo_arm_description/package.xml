<?xml version="1.0"?>
<!-- A six-axis arm with the UR5's published kinematics and a two-finger hand, described the way
     public robot description packages are (package:// meshes, a world root link, no
     acceleration limits). centric's URDF import and scene tests use it; see models/README.md. -->
<package format="3">
  <name>demo_arm_description</name>
  <version>1.0.0</version>
  <description>Demo arm for centric's URDF support</description>
  <maintainer email="centric@localhost">centric</maintainer>
  <license>MIT</license>
</package>
