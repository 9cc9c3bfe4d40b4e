<?xml version="1.0"?>
<!--
  Cable-driven 6-DOF dental manipulator, asymmetric configuration (with the L-shaped part).

  Where the numbers come from:
  * Link lengths: the dental paper ("Compliant control and compensation for a compact
    cable-driven dental manipulator"), Table I, asymmetric column, converted to metres:
      l'2 = 90.50 mm  L-shaped offset, perpendicular to the upper arm     -> joint_3 origin z
      l'3 = 77.50 mm  joint 2 to joint 3 along the upper arm                -> joint_3 origin x
      l'4 = 97.50 mm  joint 3 to the wrist centre O6 along the forearm      -> joint_4 + joint_5 x
      l'5 = 74.02 mm  wrist centre to the drill mount along the last axis   -> tool0 origin x
      l'6 = 118.39 mm drill, mounted perpendicular to the last axis         -> tool0 origin z
  * Geometry of Eq. (1)-(3): joint 1 vertical through the base origin, joints 2 and 3 parallel
    and horizontal, the wrist axes 4, 5, 6 meeting in O6. At zero the arm lies along +x, the
    L-part points up and the drill points down (-z), the pose of Eq. (1)-(3) with all angles 0.
    The wrist is roll-pitch-roll (4 along the forearm, 5 across, 6 along the forearm at zero),
    so its singularity is theta5 = 0.
  * Base height l0 = 0.100 m (joint_2 origin z): NOT in the paper, which only names the base
    origin (x0, y0, z0). A placeholder: measure it on the bench.
  * Joint_4 origin 0.040 m along the forearm: where the roll bearing sits is not given; any
    point on the forearm axis gives the same kinematics (joint_5 origin = 0.0975 - 0.040).
  * ft_sensor (ATI mini45, 15.7 mm thick): assumed 0.030 m beyond O6 on the last link, its z
    along the last axis. Not dimensioned in the paper.
  * Joint limits: NOT in the paper (Fig. 2(h) only says joints 2 and 3 rotate "within their
    joint limits"). Chosen for the cable routing: +-170 deg base yaw, +-90 deg shoulder,
    +-150 deg elbow, +-270 deg on the two roll joints 4 and 6 (the tendon-sheath pulleys can
    wrap more than one half turn), +-120 deg wrist pitch. Velocity 3.14 rad/s and effort
    (1.5 N m proximal, 0.5 N m distal) are DYNAMIXEL-class figures after the cable, assumed.
  * Inertials: plausible aluminium/PLA parts (mass and a box inertia), not measured.
-->
<robot name="dental_asymmetric">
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

  <!-- L-shaped part: l'3 along the upper arm, l'2 perpendicular to it -->
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.0775 0 0.0905" rpy="0 0 0"/>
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

  <!-- wrist centre O6: l'4 = 0.040 + 0.0575 from joint 3 -->
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0.0575 0 0" rpy="0 0 0"/>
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
  <!-- last link: the mini45, the drill holder (l'5) and the perpendicular drill (l'6) -->
  <link name="link_6">
    <inertial>
      <origin xyz="0.050 0 -0.040" rpy="0 0 0"/>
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

  <!-- drill tip: l'5 along the last axis, then l'6 down the drill; tool0 z points along the drill -->
  <joint name="joint_6-tool0" type="fixed">
    <parent link="link_6"/>
    <child link="tool0"/>
    <origin xyz="0.07402 0 -0.11839" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="tool0"/>
</robot>
