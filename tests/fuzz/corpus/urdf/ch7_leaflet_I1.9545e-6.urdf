<?xml version="1.0"?>
<!-- The rigid leaflet of the thesis's chapter VII model with HALF the inertia,
  I = 1.9545e-6 kg m^2/m about the hinge (the ch. VII blood runs, Tables VII.3-VII.4). The thesis
  gives only I; this file takes half the mass (0.0121 kg/m, rho 550) at the same geometry, so
  izz about the centre of mass = 1.9545e-6 - 0.0121 (0.011)^2 = 1.9545e-6 - 1.4641e-6 = 4.904e-7.
  Geometry, hinge, frames and stops as in tue_leaflet.urdf. -->
<robot name="ch7_leaflet_I1.9545e-6">
  <link name="channel"/>
  <link name="leaflet">
    <inertial>
      <origin xyz="0 -0.011 0" rpy="0 0 0"/>
      <mass value="0.0121"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="4.904e-7"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.011 0" rpy="0 0 0"/>
      <geometry><box size="0.001 0.022 1"/></geometry>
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
