<?xml version="1.0"?>
<!-- The flexible tissue-engineered leaflet of the thesis's chapter XI (REFERENCE.md §4), for
  flexible_leaflet_ch11.toml. The URDF gives what a beam leaflet needs besides its stiffness:
  the hinge (joint origin: the upstream cavity edge, (l1, h) = (0.04, 0.02)), the initial
  angle (valvefsi_initial = 0: hanging straight down, the thesis's theta_0 = 0), the length and
  thickness (collision box: 15 mm, 0.6 mm) and the mass per metre of depth (inertial mass).
  Choices (the thesis gives neither): length 15 mm (its figure axes), density 1100 kg/m^3
  (tissue), so mass = 1100 x 0.0006 x 0.015 = 9.9e-3 kg/m. The thickness 0.6 mm is the
  thesis's (EI = E t^3 / 12 = 1.5 MPa x 0.6^3 mm^3 / 12 = 2.7e-5 N m^2). The limits are
  required by URDF for a revolute joint; a beam leaflet does not use them (no stops). -->
<robot name="ch11_leaflet">
  <link name="channel"/>
  <link name="leaflet">
    <inertial>
      <origin xyz="0 -0.0075 0" rpy="0 0 0"/>
      <mass value="0.0099"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1.86e-7"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.0075 0" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.015 1"/></geometry>
    </collision>
  </link>
  <joint name="hinge" type="revolute" valvefsi_initial="0">
    <parent link="channel"/>
    <child link="leaflet"/>
    <origin xyz="0.04 0.02 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="1.6" effort="0" velocity="0"/>
  </joint>
</robot>
