<?xml version="1.0"?>
<!--
  Cable-driven 6-DOF dental manipulator, symmetric configuration (the earlier design, no L-part).

  Where the numbers come from:
  * Link lengths: the dental paper ("Compliant control and compensation for a compact
    cable-driven dental manipulator"), Table I, symmetric column, converted to metres:
      l3 = 53.50 mm   joint 2 to joint 3 along the upper arm                -> joint_3 origin x
      l4 = 97.80 mm   joint 3 to the wrist centre O6 along the forearm      -> joint_4 + joint_5 x
      l6 = 178.40 mm  wrist centre to the drill tip, the drill along the last axis -> tool0 x
    No L-shaped offset (l2 = 0): the same family as Eq. (1)-(3).
  * Geometry of Eq. (1)-(3): joint 1 vertical through the base origin, joints 2 and 3 parallel
    and horizontal, the wrist axes 4, 5, 6 meeting in O6. At zero the arm and the drill lie
    along +x. The wrist is roll-pitch-roll, singular at theta5 = 0.
  * Base height l0 = 0.100 m (joint_2 origin z): NOT in the paper; the same placeholder as the
    asymmetric URDF so the two workspaces compare. Measure it on the bench.
  * Joint_4 origin 0.040 m along the forearm: not given; any point on the forearm axis gives the
    same kinematics (joint_5 origin = 0.0978 - 0.040).
  * ft_sensor (ATI mini45): assumed 0.030 m beyond O6 on the last link, z along the last axis.
  * Joint limits, velocities, efforts, inertials: the same assumptions as dental_asymmetric.urdf
    (not in the paper): +-170, +-90, +-150, +-270, +-120, +-270 deg.
-->
<robot name="dental_symmetric">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.80"/>
      <inertia ixx="1.2e-3" ixy="0" ixz="0" iyy="1.2e-3" iyz="0" izz="1.6e-3"/>
    </inertial>
  </link>

  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="3.14" effort="1.5"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.30"/>
      <inertia ixx="3.0e-4" ixy="0" ixz="0" iyy="3.0e-4" iyz="0" izz="1.0e-4"/>
    </inertial>
  </link>

  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0.100" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="3.14" effort="1.5"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.040 0 0.045" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="2.0e-4" ixy="0" ixz="0" iyy="3.0e-4" iyz="0" izz="2.0e-4"/>
    </inertial>
  </link>

  <!-- upper arm l3, no L-shaped offset -->
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.0535 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" velocity="3.14" effort="1.5"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0.020 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="2.0e-5" ixy="0" ixz="0" iyy="5.0e-5" iyz="0" izz="5.0e-5"/>
    </inertial>
  </link>

  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.040 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" velocity="3.14" effort="0.5"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0.030 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="1.5e-5" ixy="0" ixz="0" iyy="4.0e-5" iyz="0" izz="4.0e-5"/>
    </inertial>
  </link>

  <!-- wrist centre O6: l4 = 0.040 + 0.0578 from joint 3 -->
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0.0578 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="3.14" effort="0.5"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="5.0e-6" ixy="0" ixz="0" iyy="5.0e-6" iyz="0" izz="5.0e-6"/>
    </inertial>
  </link>

  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" velocity="3.14" effort="0.5"/>
  </joint>
  <!-- last link: the mini45 and the drill along the last axis (l6) -->
  <link name="link_6">
    <inertial>
      <origin xyz="0.090 0 0" rpy="0 0 0"/>
      <mass value="0.20"/>
      <inertia ixx="2.0e-4" ixy="0" ixz="0" iyy="2.5e-4" iyz="0" izz="1.0e-4"/>
    </inertial>
  </link>

  <joint name="joint_6-ft_sensor" type="fixed">
    <parent link="link_6"/>
    <child link="ft_sensor"/>
    <origin xyz="0.030 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="ft_sensor"/>

  <!-- drill tip: l6 along the last axis; tool0 z points along the drill -->
  <joint name="joint_6-tool0" type="fixed">
    <parent link="link_6"/>
    <child link="tool0"/>
    <origin xyz="0.1784 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="tool0"/>
</robot>
