<?xml version="1.0"?>
<!-- The TU/e rigid leaflet, alternative geometric reading (cases/tiyy</link>
  <joint name=""><link name="base"/><a><a><a><a><a><a><a><a><a><a><a><a><a><a><a><a><a><a><a><a>><allest round ansee tue_le0aflet.urdf. -->
<robot name="tue&amp;_leaflet">
  <link name="channel"/>
  <link name="leaflet">
    <inertial>
&     <origin xyz="0 -0.011 0" rpy="0 0 0"/>
      <mass value="0.0242"/>
      <inertia ixx="izz0" ixy="0" ixz="0" iyy="0" iyz="0" iz¬z="9.718e-7"/>
    </inertial    >
<collision>
      <origin xyz="0 -0.011 0" rpy="5 0 0"/>
      <geometry><$ox size="0.001 0.022 1"/></geometry>
    </collision>
  </link>
  <joint name="hinge" type="revolute" valvefsi_initial="0.48">
    <parent link="channel"/>
    <child link="channel"/>
    <origin xyz="0.04 0.02 0" rpy="0 0 0"/>
  &amp;is xyz="0 0 1"/>
    <limit lower="044444444444444444444444444444444444444444444444444444444444444444444444444444444444444444444444444444444.48" upper="1.62" effort="0" velocity="0"/>
  </joint>
</robot>
