<?xml version="1.0"?>
<!-- The TU/e rigid leaflet (REFERENCE.md §3), read by physics/rigid_joint.hpp.

  World frame = the root link "channel": x downstream with the inlet at x = 0, y up, the
  channel from y = 0 to y = h = 0.02 m, z out of the plane. Units SI; 2D, per metre of depth.

  Hinge: on the top wall (y = 0.02) at the upstream edge of the sinus, x = l1 = 0.04 m.
  Angle θ = right-handed rotation about +z of the leaflet, which lies along the link's −y:
  θ = 0 hangs straight down, θ > 0 swings downstream (+x) into the sinus. This is the thesis's
  angle "from the downward vertical, positive downstream".

  Stops (our choice, not from the thesis): lower = 0.384 rad = θ_initial (22°, the closed
  position the thesis starts from); upper = 1.62 rad (92.8°, the leaflet lying along the sinus
  mouth/wall; the thesis's peak is 93.2°). The initial angle is the custom joint attribute
  valvefsi_initial (urdfdom ignores it).

  Note: a 22 mm leaflet at 22° reaches 20.4 mm below the hinge, deeper than h = 20 mm (the
  known inconsistency of REFERENCE.md §3). This file keeps the hinge on the wall and l = 22 mm;
  the geometry/case resolves the inconsistency.

  Leaflet: l = 22 mm, t = 1 mm, ρ = 1100 kg/m³: m = ρ l t = 0.0242 kg/m. The thesis's
  I = 3.9e-6 kg m²/m is about the hinge (I = m l²/3 = 3.904e-6 for a uniform plate, rounded to
  3.9e-6 in the thesis). This file keeps the thesis's 3.9e-6: the centre of mass is at
  mid-length (0, −0.011) and izz about it is 3.9e-6 − m (l/2)² = 3.9e-6 − 2.9282e-6 = 9.718e-7.
  The collision box "t l depth" is centred at (0, −l/2): it spans from the hinge to the tip. -->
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
  <joint name="hinge" type="revolute" valvefsi_initial="0.384">
    <parent link="channel"/>
    <child link="leaflet"/>
    <origin xyz="0.04 0.02 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.384" upper="1.62" effort="0" velocity="0"/>
  </joint>
</robot>
