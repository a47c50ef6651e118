<?xml version="1.0"?>
<!-- A ch. XI flexible leaflet long enough to close the channel, for flexible_leaflet_closure.toml:
  the ch11_leaflet.urdf leaflet (hinge at the upstream cavity edge (0.04, 0.02), thickness
  0.6 mm, density 1100 kg/m^3) but 21 mm long, so that the 20 mm channel's bottom wall stops
  its tip: it coapts against the opposite wall. Initial angle 0.36 rad: the tip's lower corner
  0.26 mm above the wall (contact at min_gap = 0.1 mm comes at about 0.34 rad).
  mass = 1100 x 0.0006 x 0.021 = 1.386e-2 kg/m; izz = m L^2 / 12 = 5.09e-7 kg m^2/m about the
  centre. The limits are required by URDF for a revolute joint; a beam leaflet does not use them. -->
<robot name="ch11_leaflet_coapting">
  <link name="channel"/>
  <link name="leaflet">
    <inertial>
      <origin xyz="0 -0.0105 0" rpy="0 0 0"/>
      <mass value="0.01386"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="5.09e-7"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.0105 0" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.021 1"/></geometry>
    </collision>
  </link>
  <joint name="hinge" type="revolute" valvefsi_initial="0.36">
    <parent link="channel"/>
    <child link="leaflet"/>
    <origin xyz="0.04 0.02 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="1.6" effort="0" velocity="0"/>
  </joint>
</robot>
