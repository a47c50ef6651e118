<robot name="r"><link name="base"/>
<link name="leaf"><inertial><origin xyz="nan 0 0" rpy="0 0 0"/><mass value="inf"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="nan"/></inertial>
<collision><origin xyz="0 -1e308 0" rpy="0 0 1e308"/><geometry><box size="1e400 -0 1"/></geometry></collision></link>
<joint name="hinge" type="revolute" valvefsi_initial="nan"><parent link="base"/><child link="leaf"/>
<origin xyz="inf -inf 0" rpy="0 0 nan"/><axis xyz="nan 0 1"/><limit lower="nan" upper="-inf" effort="0" velocity="0"/></joint></robot>
