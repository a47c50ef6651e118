<?xml version="1.0"?>
<!-- A valid revolute joint with axis −z and a turned origin (ψ = 0.1): θ = ψ − q, so the
     URDF's q ∈ [−0.5, 0.2] gives θ ∈ [−0.1, 0.6] and valvefsi_initial q = −0.3 gives θ = 0.4. -->
<robot name="minus_z">
  <link name="wall"/>
  <link name="flap">
    <inertial><origin xyz="0.001 -0.01 0"/><mass value="0.02"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1e-6"/></inertial>
    <collision><origin xyz="0 -0.01 0"/><geometry><box size="0.001 0.02 1"/></geometry></collision>
  </link>
  <joint name="pivot" type="revolute" valvefsi_initial="-0.3">
    <parent link="wall"/><child link="flap"/>
    <origin xyz="0.01 0.02 0" rpy="0 0 0.1"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.5" upper="0.2" effort="0" velocity="0"/>
  </joint>
</robot>
