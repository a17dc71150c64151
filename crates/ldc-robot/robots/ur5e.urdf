<?xml version="1.0"?>
<!--
  Universal Robots UR5e, six revolute joints, for ldcurves (docs/robots.md).

  Kinematics: the UR5e's Denavit-Hartenberg parameters, and masses and
  centres of mass of links 1-6 in the DH frames, as Universal Robots
  publishes them ("DH parameters for calculations of kinematics and
  dynamics", universal-robots.com, UR5e column):
    d = (0.1625, 0, 0, 0.1333, 0.0997, 0.0996) m
    a = (0, -0.425, -0.3922, 0, 0, 0) m
    alpha = (pi/2, 0, 0, pi/2, -pi/2, 0)
    mass = (3.761, 8.058, 2.846, 1.37, 1.3, 0.365) kg
  Inertia tensors about the centres of mass, in the DH frames: Universal
  Robots' ROS description (Universal_Robots_ROS2_Description,
  config/ur5e/physical_parameters.yaml, "tensor"). Joint limits of that
  description's joint_limits.yaml: +-2 pi, the elbow +-pi.

  Frames: link i's frame is DH frame i-1 turned by joint i (so every joint
  turns about its own z axis); joint i+1's origin is then
  Tz(d_i) Tx(a_i) Rx(alpha_i), i.e. xyz="a_i 0 d_i" rpy="alpha_i 0 0", and
  each inertial sits at that transform of the published centre of mass,
  its axes those of DH frame i. The flange is DH frame 6.

  The gazebo, transmission and ros2_control elements, the package://
  meshes and the vendor attributes below are there to exercise the
  reader's tolerance of real files; the metric ignores them.
-->
<robot name="ur5e" xmlns:xacro="http://wiki.ros.org/xacro">
  <link name="world"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <inertial>
      <mass value="4.0"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.00443333156" ixy="0" ixz="0" iyy="0.00443333156" iyz="0" izz="0.0072"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/base.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/collision/base.stl"/></geometry>
    </collision>
  </link>
  <link name="shoulder_link">
    <inertial>
      <mass value="3.761"/>
      <origin xyz="0 -0.00193 0.13689" rpy="1.5707963267948966 0 0"/>
      <inertia ixx="0.0070021" ixy="7.3e-07" ixz="-1.053e-05" iyy="0.00648091" iyz="0.00049994" izz="0.00657286"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/shoulder.dae"/></geometry>
    </visual>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14159"/>
    <dynamics damping="0" friction="0"/>
    <safety_controller soft_lower_limit="-6.133185307" soft_upper_limit="6.133185307" k_position="20" k_velocity="0"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <mass value="8.058"/>
      <origin xyz="-0.2125 0 0.11336" rpy="0 0 0"/>
      <inertia ixx="0.01505885" ixy="-5.4e-05" ixz="5.63e-06" iyy="0.33388086" iyz="-1.81e-06" izz="0.33247207"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/upper_arm.dae"/></geometry>
    </visual>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.1625" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14159"/>
    <dynamics damping="0" friction="0"/>
    <safety_controller soft_lower_limit="-6.133185307" soft_upper_limit="6.133185307" k_position="20" k_velocity="0"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <mass value="2.846"/>
      <origin xyz="-0.2422 0 0.0265" rpy="0 0 0"/>
      <inertia ixx="0.00399632" ixy="-1.365e-05" ixz="0.00137272" iyy="0.07879254" iyz="-6.6e-06" izz="0.0784851"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/forearm.dae"/></geometry>
    </visual>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150" velocity="3.14159"/>
    <dynamics damping="0" friction="0"/>
    <safety_controller soft_lower_limit="-2.991592654" soft_upper_limit="2.991592654" k_position="20" k_velocity="0"/>
  </joint>
  <link name="wrist_1_link">
    <inertial>
      <mass value="1.37"/>
      <origin xyz="0 -0.01634 0.1315" rpy="1.5707963267948966 0 0"/>
      <inertia ixx="0.00165491" ixy="-2.82e-06" ixz="-4.38e-06" iyy="0.00135962" iyz="0.00010157" izz="0.00126279"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/wrist_1.dae"/></geometry>
    </visual>
  </link>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14159"/>
    <dynamics damping="0" friction="0"/>
    <safety_controller soft_lower_limit="-6.133185307" soft_upper_limit="6.133185307" k_position="20" k_velocity="0"/>
  </joint>
  <link name="wrist_2_link">
    <inertial>
      <mass value="1.3"/>
      <origin xyz="0 0.01634 0.0979" rpy="-1.5707963267948966 0 0"/>
      <inertia ixx="0.00135617" ixy="-2.74e-06" ixz="4.44e-06" iyy="0.00127827" iyz="-5.048e-05" izz="0.00096614"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/wrist_2.dae"/></geometry>
    </visual>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.1333" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14159"/>
    <dynamics damping="0" friction="0"/>
    <safety_controller soft_lower_limit="-6.133185307" soft_upper_limit="6.133185307" k_position="20" k_velocity="0"/>
  </joint>
  <link name="wrist_3_link">
    <inertial>
      <mass value="0.365"/>
      <origin xyz="0 0 0.098441" rpy="0 0 0"/>
      <inertia ixx="0.00018694" ixy="6e-08" ixz="-1.7e-07" iyy="0.00018908" iyz="-9.2e-07" izz="0.00025756"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/wrist_3.dae"/></geometry>
    </visual>
  </link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.0997" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14159"/>
    <dynamics damping="0" friction="0"/>
    <safety_controller soft_lower_limit="-6.133185307" soft_upper_limit="6.133185307" k_position="20" k_velocity="0"/>
  </joint>
  <link name="flange"/>
  <joint name="wrist_3-flange" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="flange"/>
    <origin xyz="0 0 0.0996" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <gazebo reference="shoulder_link">
    <selfCollide>true</selfCollide>
  </gazebo>
  <transmission name="shoulder_pan_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_pan_joint">
      <hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface>
    </joint>
    <actuator name="shoulder_pan_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <ros2_control name="ur5e" type="system">
    <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    <joint name="shoulder_pan_joint"><command_interface name="position"/></joint>
  </ros2_control>
</robot>
