<?xml version="1.0"?>
<!-- The two leaflets of the ATS Open Pivot 22 mm valve with their shape from a file, for
  cases/bileaflet_2d_straight_geometry.toml: everything as in ats22_bileaflet.urdf (pivots, mass
  properties, limits, initial angles, the angle convention), except the collision shape, which is
  cases/geometry/ats22_leaflet.brep in each link's frame (made by cases/geometry/ats22_leaflet.geo):
  the same 11.065961 mm x 0.7 mm plate, pivoted 2 mm from its outer edge. Both URDF limits are
  stops on this path; the closed one (phi = 20 deg) is never reached, the leaflets seat on the
  housing at about 25.5 deg. -->
<robot name="ats22_bileaflet">
  <link name="conduit"/>
  <link name="leaflet_upper">
    <inertial>
      <origin xyz="0 -0.003532980 0" rpy="0 0 0"/>
      <mass value="0.0154923454"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1.5872617e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../geometry/ats22_leaflet.brep"/></geometry>
    </collision>
  </link>
  <link name="leaflet_lower">
    <inertial>
      <origin xyz="0 -0.003532980 0" rpy="0 0 0"/>
      <mass value="0.0154923454"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1.5872617e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../geometry/ats22_leaflet.brep"/></geometry>
    </collision>
  </link>
  <joint name="upper" type="revolute" valvefsi_initial="0.453785605519">
    <parent link="conduit"/>
    <child link="leaflet_upper"/>
    <origin xyz="0.05 0.008389468 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.34906585" upper="1.48352986" effort="0" velocity="0"/>
  </joint>
  <joint name="lower" type="revolute" valvefsi_initial="2.68780704807">
    <parent link="conduit"/>
    <child link="leaflet_lower"/>
    <origin xyz="0.05 -0.008389468 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="1.65806279" upper="2.7925268" effort="0" velocity="0"/>
  </joint>
</robot>
