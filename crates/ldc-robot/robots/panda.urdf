<?xml version="1.0"?>
<!--
  Franka Emika (Franka Robotics) Panda, seven revolute joints, for ldcurves
  (docs/robots.md).

  Kinematics and joint limits: Franka's published Denavit-Hartenberg
  parameters (modified convention) and limits, "Robot and interface
  specifications" of the Franka Control Interface documentation:
    d1 = 0.333, d3 = 0.316, a4 = 0.0825, a5 = -0.0825, d5 = 0.384,
    a7 = 0.088, flange d = 0.107 (m); alpha = -pi/2, pi/2, pi/2, -pi/2,
    pi/2, pi/2 for joints 2-7;
    q1, q3, q5, q7 in [-2.8973, 2.8973], q2 in [-1.7628, 1.7628],
    q4 in [-3.0718, -0.0698], q6 in [-0.0175, 3.7525] (rad).
  Written in the frames of Franka's own URDF (franka_description), where
  joint i's origin is the DH row of joint i.
  Masses, centres of mass and inertia tensors (about the centre of mass,
  link frame axes) of links 1-7: Franka's franka_description,
  robots/panda/inertials.yaml (Apache-2.0).

  The drake, gazebo, transmission, frame and self_collision_checking
  elements and attributes, and the package:// meshes, are there to exercise
  the reader's tolerance of real files; the metric ignores them.
-->
<robot name="panda" xmlns:drake="http://drake.mit.edu">
  <link name="panda_link0">
    <inertial>
      <origin xyz="-0.0172 0.0004 0.0745" rpy="0 0 0"/>
      <mass value="2.3966"/>
      <inertia ixx="0.0090" ixy="0.0" ixz="0.0020" iyy="0.0115" iyz="0.0" izz="0.0085"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_description/meshes/visual/link0.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://franka_description/meshes/collision/link0.stl"/></geometry>
    </collision>
    <self_collision_checking>
      <origin xyz="-0.075 0 0.06" rpy="0 1.5707963267948966 0"/>
      <geometry><capsule radius="0.06" length="0.03"/></geometry>
    </self_collision_checking>
  </link>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0.00033 -0.02204 -0.04762" rpy="0 0 0"/>
      <mass value="2.7907"/>
      <inertia ixx="0.01564782655" ixy="5.31236e-06" ixz="-3.676721e-05" iyy="0.01439883526" iyz="-0.00248480843" izz="0.00500443991"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_description/meshes/visual/link1.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://franka_description/meshes/collision/link1.stl"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.175" drake:acceleration="15"/>
    <drake:rotor_inertia value="0.0"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="0.00038 -0.09211 0.01908" rpy="0 0 0"/>
      <mass value="2.542"/>
      <inertia ixx="0.01662427728" ixy="3.086077e-05" ixz="8.3594e-06" iyy="0.00462501261" iyz="0.0035589983" izz="0.01545124526"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_description/meshes/visual/link2.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://franka_description/meshes/collision/link2.stl"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-1.7628" upper="1.7628" velocity="2.175" drake:acceleration="15"/>
    <drake:rotor_inertia value="0.0"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-1.7628" soft_upper_limit="1.7628"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.05152 0.01696 -0.02971" rpy="0 0 0"/>
      <mass value="2.2513"/>
      <inertia ixx="0.00631741992" ixy="0.00097309955" ixz="0.00292525834" iyy="0.00866285493" iyz="0.00093469224" izz="0.00657804051"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_description/meshes/visual/link3.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://franka_description/meshes/collision/link3.stl"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.175" drake:acceleration="15"/>
    <drake:rotor_inertia value="0.0"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.05113 0.05825 0.01698" rpy="0 0 0"/>
      <mass value="2.2037"/>
      <inertia ixx="0.03452998321913202" ixy="0.01322552265982813" ixz="0.01015142998484113" iyy="0.028881621933049058" iyz="-0.0009762833870704552" izz="0.04125471171146641"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_description/meshes/visual/link4.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://franka_description/meshes/collision/link4.stl"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-3.0718" upper="-0.0698" velocity="2.175" drake:acceleration="15"/>
    <drake:rotor_inertia value="0.0"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-3.0718" soft_upper_limit="-0.0698"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="-5e-05 0.0373 -0.0928" rpy="0 0 0"/>
      <mass value="2.2855"/>
      <inertia ixx="0.02297014781" ixy="-9.49345e-06" ixz="-2.063156e-05" iyy="0.02095060919" iyz="0.00382345782" izz="0.00430606551"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_description/meshes/visual/link5.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://franka_description/meshes/collision/link5.stl"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <axis xyz="0 0 1"/>
    <limit effort="12" lower="-2.8973" upper="2.8973" velocity="2.61" drake:acceleration="15"/>
    <drake:rotor_inertia value="0.0"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.06572 -0.00371 0.00153" rpy="0 0 0"/>
      <mass value="1.353"/>
      <inertia ixx="0.00087964522" ixy="-0.00021487814" ixz="-0.00011911662" iyy="0.00277796968" iyz="1.274322e-05" izz="0.00286701969"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_description/meshes/visual/link6.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://franka_description/meshes/collision/link6.stl"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <axis xyz="0 0 1"/>
    <limit effort="12" lower="-0.0175" upper="3.7525" velocity="2.61" drake:acceleration="15"/>
    <drake:rotor_inertia value="0.0"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-0.0175" soft_upper_limit="3.7525"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0.00089 -0.00044 0.05491" rpy="0 0 0"/>
      <mass value="0.35973"/>
      <inertia ixx="0.00019541063" ixy="1.65231e-06" ixz="1.48826e-06" iyy="0.00019210361" iyz="-1.31132e-06" izz="0.00017936256"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_description/meshes/visual/link7.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://franka_description/meshes/collision/link7.stl"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <axis xyz="0 0 1"/>
    <limit effort="12" lower="-2.8973" upper="2.8973" velocity="2.61" drake:acceleration="15"/>
    <drake:rotor_inertia value="0.0"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="panda_joint8" type="fixed">
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
  </joint>
  <frame name="panda_flange_frame" link="panda_link8" xyz="0 0 0" rpy="0 0 0"/>
  <gazebo reference="panda_link7">
    <material>Gazebo/White</material>
    <selfCollide>false</selfCollide>
  </gazebo>
  <transmission name="panda_tran1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint1">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="panda_motor1">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <drake:collision_filter_group name="group_link57">
    <drake:member link="panda_link5"/>
    <drake:member link="panda_link7"/>
    <drake:ignored_collision_filter_group name="group_link57"/>
  </drake:collision_filter_group>
</robot>
