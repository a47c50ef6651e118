<?xml version="1.0"?>
<!-- The TU/e rigid leaflet, alternative geometric reading (cases/tue_validation_long_leaflet.toml):
  everything as in tue_leaflet.urdf (22 mm x 1 mm lexane leaflet, I = 3.9e-6 kg m^2/m about the
  hinge at (0.04, 0.02), open stop 1.62 rad), except the closed position. A 22 mm leaflet at the
  thesis's 22 deg pokes 0.4 mm through the floor of the 20 mm channel; at 0.48 rad (27.5 deg) it
  is the smallest round angle that leaves the mesher's minimum gap (0.2 mm) to the floor. So this
  reading meshes the full length and closes the valve at 0.48 rad: closed stop = initial angle = 0.48.
  Frames, units and the angle convention: see tue_leaflet.urdf. -->
<robot name="tue_leaflet">
  <link name="channel"/>
  <link name="leaflet">
    <inertial>
      <origin xyz="0 -0.011 0" rpy="0 0 0"/>
      <mass value="0.0242"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="9.718e-7"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.011 0" rpy="0 0 0"/>
      <geometry><box size="0.001 0.022 1"/></geometry>
    </collision>
  </link>
  <joint name="hinge" type="revolute" valvefsi_initial="0.48">
    <parent link="channel"/>
    <child link="leaflet"/>
    <origin xyz="0.04 0.02 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.48" upper="1.62" effort="0" velocity="0"/>
  </joint>
</robot>
