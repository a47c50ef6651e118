<?xml version="1.0"?>
<!-- A tilting-disc valve's disc (cases/tilting_disc_2d.toml, whose header gives the design and its
  sources), one revolute joint read by physics/rigid_joint.hpp:
  - the pivot (joint origin) on the valve plane x = 0.05 m at y = 3.945270 mm: with the disc below
    both its ends leave a 5e-5 m clearance to the 20 mm seat ring at 10 deg (closed);
  - the shape: cases/geometry/tilting_disc.brep, a plate 20.030663 mm long (the disc's diameter)
    and 1 mm thick along the link's -y, the pivot 6.009199 mm (0.3 L) from its minor (upper) end;
  - the angle θ (physics/rigid_joint.hpp) is φ, the disc's angle from the valve plane, as for the
    bileaflet valve's upper leaflet: opening turns the major end downstream;
  - limits: the opening stop φ = 75° (1.308997 rad, the Medtronic Hall's aortic opening angle); the
    other limit (5°) is never reached: the disc closes on contact with the ring at about 10°;
  - initial: φ = 11°, just open;
  - mass per metre of depth ρ L t with ρ = 2000 kg/m³ (pyrolytic carbon over graphite): 0.040061325
    kg/m; izz about the centre m (L² + t²)/12 = 1.342814e-06 kg m²/m, the centre L/2 - e = 4.006133 mm
    below the pivot (1.985762e-06 about it). -->
<robot name="tilting_disc">
  <link name="conduit"/>
  <link name="disc">
    <inertial>
      <origin xyz="0 -0.004006133 0" rpy="0 0 0"/>
      <mass value="0.040061325"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1.342814e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../geometry/tilting_disc.brep"/></geometry>
    </collision>
  </link>
  <joint name="pivot" type="revolute" valvefsi_initial="0.191986218">
    <parent link="conduit"/>
    <child link="disc"/>
    <origin xyz="0.05 0.003945270 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.087266463" upper="1.308996939" effort="0" velocity="0"/>
  </joint>
</robot>
