<?xml version="1.0"?>
<!-- A parallel-jaw gripper for graspkit's tests: a palm, two sliding jaws (the second a mimic of the first) with
     rubber pads, and a frame-only tool centre point. Written for graspkit; CC0. -->
<robot name="jaw_gripper">
  <link name="palm">
    <visual><origin xyz="0 0 0.02"/><geometry><box size="0.04 0.12 0.04"/></geometry></visual>
    <collision><origin xyz="0 0 0.02"/><geometry><box size="0.04 0.12 0.04"/></geometry></collision>
  </link>
  <link name="tcp"/>
  <joint name="tcp_joint" type="fixed">
    <parent link="palm"/><child link="tcp"/><origin xyz="0 0 0.1"/>
  </joint>
  <link name="left_jaw">
    <collision><origin xyz="0 0.005 0.03"/><geometry><box size="0.02 0.01 0.06"/></geometry></collision>
  </link>
  <link name="right_jaw">
    <visual><origin xyz="0 -0.005 0.03"/><geometry><cylinder radius="0.005" length="0.06"/></geometry></visual>
    <collision><origin xyz="0 -0.005 0.03"/><geometry><box size="0.02 0.01 0.06"/></geometry></collision>
  </link>
  <joint name="left_slide" type="prismatic">
    <parent link="palm"/><child link="left_jaw"/><origin xyz="0 0 0.04"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.05" effort="20" velocity="0.1"/>
  </joint>
  <joint name="right_slide" type="prismatic">
    <parent link="palm"/><child link="right_jaw"/><origin xyz="0 0 0.04"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.05" effort="20" velocity="0.1"/>
    <mimic joint="left_slide"/>
  </joint>
</robot>
