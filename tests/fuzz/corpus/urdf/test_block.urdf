<?xml version="1.0"?>
<!-- A valid prismatic joint (issue 4: rigid block in a channel): slides along the world
     direction (1, 1)/√2: the joint origin is turned by ψ = π/4 and the axis is "2 0 0"
     (normalised). Limits and initial are positions [m]. -->
<robot name="block">
  <link name="channel"/>
  <link name="block">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.01 0.004 1"/></geometry></collision>
  </link>
  <joint name="slide" type="prismatic" valvefsi_initial="0.001">
    <parent link="channel"/><child link="block"/>
    <origin xyz="0.05 0.01 0" rpy="0 0 0.7853981633974483"/>
    <axis xyz="2 0 0"/>
    <limit lower="-0.002" upper="0.003" effort="0" velocity="0"/>
  </joint>
</robot>
