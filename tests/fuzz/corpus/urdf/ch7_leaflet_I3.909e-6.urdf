<?xml version="1.0"?>
<!-- The rigid leaflet of the thesis's chapter VII 2D aortic-valve model (REFERENCE.md §2.2),
  with I = 3.909e-6 kg m^2/m about the hinge (the ch. VII water runs; "3.909 kg mm^2").
  Geometry, hinge, frames and stops as in tue_leaflet.urdf (22 mm x 1 mm box, hinge (0.04, 0.02),
  stops [0.384, 1.62] rad, initial 0.384 rad). Mass 0.0242 kg/m (22 mm x 1 mm of rho 1100);
  izz about the centre of mass = 3.909e-6 - m (l/2)^2 = 3.909e-6 - 2.9282e-6 = 9.808e-7. -->
<robot name="ch7_leaflet_I3.909e-6">
  <link name="channel"/>
  <link name="leaflet">
    <inertial>
      <origin xyz="0 -0.011 0" rpy="0 0 0"/>
      <mass value="0.0242"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="9.808e-7"/>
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
