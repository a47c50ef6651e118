<?xml version="1.0"?>
<robot name="r">
  <link name="a"><inertial><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1"/></inertial>
    <collision><origin xyz="0 -0.5 0"/><geometry><box size="0.1 1 1"/></geometry></collision>
    <collision><geometry><cylinder radius="1" length="1"/></geometry></collision></link>
  <link name="b"/>
  <link name="a"/>
  <joint name="hinge" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 -1"/><limit lower="-1" upper="1"/></joint>
  <joint name="hinge" type="prismatic"><parent link="b"/><child link="a"/><axis xyz="1 1 0"/><limit lower="0" upper="1"/></joint>
  <joint name="slide" type="prismatic" valvefsi_initial=" 0.5 x"><parent link="b"/><child link="b"/><limit lower="0" upper="1"/></joint>
</robot>
