<?xml version="1.0"?>
<!-- The TU/e rigid leaflet (REFERENCE.md §3) with its shape from a file, for
  cases/tue_validation_geometry.toml: everything as in tue_leaflet.urdf (the hinge at (0.04, 0.02),
  I = 3.9e-6 kg m^2/m about it, the stops [0.384, 1.62] rad, the angle convention), except the
  collision shape, which is cases/geometry/tue_leaflet.brep in the link frame (made by
  cases/geometry/tue_leaflet.geo): the leaflet MESHED in tue_validation.toml, 20 mm long and 1 mm
  thick along the link's -y with a rounded root (body.geometric_length = 0.020 there). The mass
  properties stay the 22 mm leaflet's, as in tue_validation.toml (REFERENCE.md §3, "known
  inconsistency"). -->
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
      <geometry><mesh filename="../geometry/tue_leaflet.brep"/></geometry>
    </collision>
  </link>
  <joint name="hinge" type="revolute" valvefsi_initial="0.384">
    <parent link="channel"/>
    <child link="leaflet"/>
    <origin xyz="0.04 0.02 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.384" upper="1.62" effort="0" velocity="0"/>
  </joint>
</robot>
