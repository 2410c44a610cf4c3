<?xml version="1.0"?>
<!-- probe: a tiny robot whose poses are easy to work out by hand, for the collision-semantics
     tests (README.md beside it gives every pose and expected answer). At slider 0.1, turn 0:
     the bar spans x 0.1..0.5, y -0.02..0.02, z 0.2..0.24 in the world. -->
<robot name="probe">
  <link name="base">
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
    </collision>
  </link>
  <link name="slider">
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <link name="turner">
    <collision>
      <origin xyz="0.2 0 0.02"/>
      <geometry><box size="0.4 0.04 0.04"/></geometry>
    </collision>
  </link>
  <!-- A 20 mm cube written in millimetres, overlapping the bar's end by 1 cm: the SRDF and the
       scenes' matrices do not name the pair, which a fixed joint joins (one rigid body). -->
  <link name="tip">
    <collision>
      <geometry><mesh filename="package://meshes/no_such_mesh.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <link name="tool"/>
  <link name="left_pad">
    <collision>
      <geometry><box size="0.02 0.02 0.12"/></geometry>
    </collision>
  </link>
  <link name="right_pad">
    <collision>
      <geometry><box size="0.02 0.02 0.12"/></geometry>
    </collision>
  </link>
  <joint name="slider_joint" type="prismatic">
    <parent link="base"/>
    <child link="slider"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" effort="10" velocity="1"/>
  </joint>
  <joint name="turn_joint" type="continuous">
    <parent link="slider"/>
    <child link="turner"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="turner"/>
    <child link="tip"/>
    <origin xyz="0.4 0 0.02"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="tip"/>
    <child link="tool"/>
    <origin xyz="0.01 0 0"/>
  </joint>
  <joint name="left_pad_joint" type="prismatic">
    <parent link="slider"/>
    <child link="left_pad"/>
    <origin xyz="0 0.06 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.05" effort="10" velocity="1"/>
  </joint>
  <!-- right = -2 * left + 0.01, from y = -0.06: its centre at y = -0.05 - 2 * left. -->
  <joint name="right_pad_joint" type="prismatic">
    <parent link="slider"/>
    <child link="right_pad"/>
    <origin xyz="0 -0.06 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="0.01" effort="10" velocity="1"/>
    <mimic joint="left_pad_joint" multiplier="-2" offset="0.01"/>
  </joint>
</robot>
