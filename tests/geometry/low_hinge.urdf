<?xml version="1.0"?>
<!-- The TU/e leaflet with its hinge 5 mm below the top wall: the leaflet crosses the floor at its
  initial angle (tests/test_valvefsi_cli.cpp, BadGeometryCli). -->
<robot name="tue_leaflet">
  <link name="channel"/>
  <link name="leaflet">
    <inertial>
      <origin xyz="0 -0.011 0" rpy="0 0 0"/>
      <mass value="0.0242"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="9.718e-7"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../../cases/geometry/tue_leaflet.brep"/></geometry>
    </collision>
  </link>
  <joint name="hinge" type="revolute" valvefsi_initial="0.384">
    <parent link="channel"/>
    <child link="leaflet"/>
    <origin xyz="0.04 0.015 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.384" upper="1.62" effort="0" velocity="0"/>
  </joint>
</robot>
