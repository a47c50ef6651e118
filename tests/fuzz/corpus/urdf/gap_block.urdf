<?xml version="1.0"?>
<!-- The block of the finite-element gap test (gap_block.toml; the thesis's 1D test case of
  ch. VII.2, REFERENCE.md §2.1, in 2D): a rectangle 10 mm long (x) and 8 mm high (y) on the
  centre line of a 10 mm channel, leaving 1 mm gaps above and below (gap fraction a = 0.2),
  sliding along x. Mass per metre of depth m = rho_s h_b L_b = 1000 x 0.008 x 0.01 = 0.08 kg/m
  (rho_s = rho_f: density ratio 1, so K = (rho_f/rho_s)(1 - a)/a = 4 by eq. VII.14).
  The box is "length-along-x height-along-y depth", centred on the joint origin. -->
<robot name="gap_block">
  <link name="channel"/>
  <link name="block">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1.1e-6"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.008 1"/></geometry>
    </collision>
  </link>
  <joint name="slide" type="prismatic" valvefsi_initial="0">
    <parent link="channel"/>
    <child link="block"/>
    <origin xyz="0.03 0.005 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.01" upper="0.01" effort="0" velocity="0"/>
  </joint>
</robot>
