<?xml version="1.0"?>
<!--
  UFACTORY xArm 6 with its parallel two-jaw gripper and coder's two cameras.
  Joint origins, axes and limits follow the vendor's kinematics (metres,
  radians); every arm joint turns about its own z axis. The visual and
  inertial shapes are simple primitives. This one file feeds both
  robot_state_publisher (rviz, tf) and the MuJoCo simulator.
-->
<robot name="xarm6_coder">
  <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
  <material name="grey"><color rgba="0.35 0.35 0.38 1"/></material>
  <material name="black"><color rgba="0.08 0.08 0.08 1"/></material>

  <link name="world"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/>
    <child link="link_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="link_base">
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.18"/></geometry>
      <material name="white"/>
    </visual>
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0106" ixy="0" ixz="0" iyy="0.0106" iyz="0" izz="0.0057"/>
    </inertial>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="link_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.267" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="50" velocity="3.14"/>
  </joint>
  <link name="link1">
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.11"/></geometry>
      <material name="white"/>
    </visual>
    <inertial>
      <origin xyz="0 0.02 -0.02" rpy="0 0 0"/>
      <mass value="2.16"/>
      <inertia ixx="0.0054" ixy="0" ixz="0" iyy="0.0051" iyz="0" izz="0.0031"/>
    </inertial>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.059" upper="2.0944" effort="50" velocity="3.14"/>
  </joint>
  <link name="link2">
    <visual>
      <origin xyz="0.027 -0.142 0.06" rpy="1.5707963 0 0.186"/>
      <geometry><cylinder radius="0.045" length="0.29"/></geometry>
      <material name="white"/>
    </visual>
    <inertial>
      <origin xyz="0.036 -0.22 0.03" rpy="0 0 0"/>
      <mass value="1.71"/>
      <inertia ixx="0.0167" ixy="0" ixz="0" iyy="0.0031" iyz="0" izz="0.0151"/>
    </inertial>
  </link>

  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.0535 -0.2845 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.927" upper="0.19198" effort="32" velocity="3.14"/>
  </joint>
  <link name="link3">
    <visual>
      <origin xyz="0.039 0.04 0.0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="white"/>
    </visual>
    <inertial>
      <origin xyz="0.07 0.1 0.01" rpy="0 0 0"/>
      <mass value="1.38"/>
      <inertia ixx="0.0053" ixy="0" ixz="0" iyy="0.0031" iyz="0" izz="0.0059"/>
    </inertial>
  </link>

  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0775 0.3425 0" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="32" velocity="3.14"/>
  </joint>
  <link name="link4">
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.042" length="0.24"/></geometry>
      <material name="white"/>
    </visual>
    <inertial>
      <origin xyz="0 -0.02 -0.1" rpy="0 0 0"/>
      <mass value="1.95"/>
      <inertia ixx="0.0109" ixy="0" ixz="0" iyy="0.0106" iyz="0" izz="0.0023"/>
    </inertial>
  </link>

  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.69297" upper="3.141593" effort="32" velocity="3.14"/>
  </joint>
  <link name="link5">
    <visual>
      <origin xyz="0.038 0.048 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.09"/></geometry>
      <material name="white"/>
    </visual>
    <inertial>
      <origin xyz="0.06 0.03 0.0" rpy="0 0 0"/>
      <mass value="1.44"/>
      <inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0029" iyz="0" izz="0.0030"/>
    </inertial>
  </link>

  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.076 0.097 0" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="20" velocity="3.14"/>
  </joint>
  <link name="link6">
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.038" length="0.02"/></geometry>
      <material name="grey"/>
    </visual>
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.17"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>

  <!-- Gripper: base on the flange, TCP 0.172 m along the tool z axis. -->
  <joint name="gripper_fix" type="fixed">
    <parent link="link6"/>
    <child link="xarm_gripper_base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="xarm_gripper_base_link">
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.13 0.1"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.13 0.1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.82"/>
      <inertia ixx="0.0013" ixy="0" ixz="0" iyy="0.0009" iyz="0" izz="0.0014"/>
    </inertial>
  </link>

  <!-- The vendor's drive joint (0..0.85 rad) is modelled as mirrored
       prismatic fingers: 0 = closed, 0.04 m each = open (0.08 m aperture). -->
  <joint name="left_finger_joint" type="prismatic">
    <parent link="xarm_gripper_base_link"/>
    <child link="left_finger"/>
    <origin xyz="0 0 0.13" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="30" velocity="0.2"/>
  </joint>
  <link name="left_finger">
    <visual>
      <origin xyz="0 0.006 0.021" rpy="0 0 0"/>
      <geometry><box size="0.02 0.012 0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0.006 0.021" rpy="0 0 0"/>
      <geometry><box size="0.02 0.012 0.06"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0.006 0.021" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00002" ixy="0" ixz="0" iyy="0.00002" iyz="0" izz="0.00001"/>
    </inertial>
  </link>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="xarm_gripper_base_link"/>
    <child link="right_finger"/>
    <origin xyz="0 0 0.13" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="30" velocity="0.2"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="right_finger">
    <visual>
      <origin xyz="0 -0.006 0.021" rpy="0 0 0"/>
      <geometry><box size="0.02 0.012 0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 -0.006 0.021" rpy="0 0 0"/>
      <geometry><box size="0.02 0.012 0.06"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 -0.006 0.021" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00002" ixy="0" ixz="0" iyy="0.00002" iyz="0" izz="0.00001"/>
    </inertial>
  </link>

  <joint name="tcp_fix" type="fixed">
    <parent link="xarm_gripper_base_link"/>
    <child link="link_tcp"/>
    <origin xyz="0 0 0.172" rpy="0 0 0"/>
  </joint>
  <link name="link_tcp"/>

  <!-- In-gripper camera: inside the gripper body, looking along the tool z
       axis (down when the tool points down), between the fingers. -->
  <joint name="camera_gripper_fix" type="fixed">
    <parent link="xarm_gripper_base_link"/>
    <child link="camera_gripper_link"/>
    <origin xyz="0.04 0 0.09" rpy="0 -1.5707963 0"/>
  </joint>
  <link name="camera_gripper_link"/>
  <joint name="camera_gripper_optical_fix" type="fixed">
    <parent link="camera_gripper_link"/>
    <child link="camera_gripper_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>
  <link name="camera_gripper_optical_frame"/>

  <!-- Over-the-shoulder camera: behind and to the right of the base, above
       the shoulder, looking at the centre of the tray (0.40, 0, 0). -->
  <joint name="camera_shoulder_fix" type="fixed">
    <parent link="world"/>
    <child link="camera_shoulder_link"/>
    <origin xyz="-0.15 -0.45 0.55" rpy="0 0.659 0.686"/>
  </joint>
  <link name="camera_shoulder_link"/>
  <joint name="camera_shoulder_optical_fix" type="fixed">
    <parent link="camera_shoulder_link"/>
    <child link="camera_shoulder_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>
  <link name="camera_shoulder_optical_frame"/>
</robot>
