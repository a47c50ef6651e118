<?xml version="1.0"?>
<!-- The two leaflets of the ATS Open Pivot 22 mm bileaflet valve (REFERENCE.md §5) in the planar
  section of mesh/bileaflet_channel.hpp, for cases/bileaflet_2d_*.toml. Two revolute joints:
  - the pivots (joint origins) on the valve plane x = 0.05 m, at y = ±8.389468 mm: with the chord
    below they leave the thesis's closed-valve tip gap 5e-5 m and a 5e-5 m clearance to the
    20.8 mm orifice at 25° (the geometry's closing fit);
  - each leaflet's collision box: chord 11.065961 mm (the full-size leaflet, not the thesis's
    95 %), thickness 0.7 mm (pyrolytic carbon), centred 3.532981 mm from the pivot along the
    link's −y, so the pivot is 2 mm (18 %) from the outer edge, as in the ATS design;
  - the angle θ of physics/rigid_joint.hpp: the upper leaflet's θ is φ, its angle from the valve
    plane; the lower leaflet, the mirror image, has θ = π − φ;
  - limits: the opening stop φ = 85° (upper θ ≤ 1.48353 rad, lower θ ≥ 1.65806 rad); the other
    limit (φ = 20°) is never reached: the leaflets close on contact with each other and the
    housing at about 25°;
  - initial: φ = 26°, just open;
  - mass per metre of depth ρ t c with ρ = 2000 kg/m³ (pyrolytic carbon): 0.0154923 kg/m; izz about the
    centre m (c² + t²)/12 = 1.58726e-07 kg m²/m (so 3.52101e-07 about the pivot). The thesis's 3D leaflet
    has I = 4.0e-9 kg m² about its pivot, 1.9e-7 kg m²/m spread over the 20.8 mm orifice: our 2D
    section is 1.8 times heavier; the leaflets' inertia is small against the fluid's added mass. -->
<robot name="ats22_bileaflet">
  <link name="conduit"/>
  <link name="leaflet_upper">
    <inertial>
      <origin xyz="0 -0.003532980 0" rpy="0 0 0"/>
      <mass value="0.0154923454"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1.5872617e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.003532980 0" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.011065961 1"/></geometry>
    </collision>
  </link>
  <link name="leaflet_lower">
    <inertial>
      <origin xyz="0 -0.003532980 0" rpy="0 0 0"/>
      <mass value="0.0154923454"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1.5872617e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.003532980 0" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.011065961 1"/></geometry>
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
