<?xml version="1.0"?>
<!-- Segway (Ninebot Elite, "cyberpod"): the robot simulator_node drives with the MPC.
     Dimensions and masses from /work/shared/reference/robot_models.md section 1.3: wheel radius
     r = 0.195 m, track L = 0.5 m (wheel joints at y = +-0.25 m), body mass 44.798 kg with its CoM
     at (a2, 0, c2) = (-0.0232, 0, 0.1668) m from the axle and inertia (A2, B2, C2) about it, wheel
     mass 2.485 kg with spin inertia 0.0559 kg m^2. The body's shape (deck, column, handlebar) is
     schematic: the reference gives no outline. base_link is the axle midpoint (x forward, z up),
     the frame the simulators publish as robot_<id>/base_link; every joint is fixed (the wheels'
     spin is not published), so robot_state_publisher sends them once on /tf_static. -->
<robot name="segway">
  <material name="segway_body"><color rgba="0.16 0.50 0.73 1"/></material>
  <material name="segway_tyre"><color rgba="0.10 0.10 0.10 1"/></material>
  <material name="segway_metal"><color rgba="0.75 0.75 0.78 1"/></material>

  <link name="base_link"/>

  <link name="body">
    <inertial>
      <origin xyz="-0.02322718759275 0 0.166845864363019"/>
      <mass value="44.798"/>
      <inertia ixx="3.604960049044268" iyy="3.836289730154863" izz="1.069672194414735"
               ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <!-- deck between the wheels -->
    <visual>
      <origin xyz="0 0 -0.02"/>
      <geometry><box size="0.40 0.40 0.10"/></geometry>
      <material name="segway_body"/>
    </visual>
    <!-- steering column -->
    <visual>
      <origin xyz="0.05 0 0.42"/>
      <geometry><box size="0.06 0.06 0.80"/></geometry>
      <material name="segway_metal"/>
    </visual>
    <!-- handlebar -->
    <visual>
      <origin xyz="0.05 0 0.84" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.02" length="0.55"/></geometry>
      <material name="segway_metal"/>
    </visual>
  </link>
  <joint name="body_joint" type="fixed">
    <parent link="base_link"/>
    <child link="body"/>
  </joint>

  <link name="left_wheel">
    <inertial>
      <mass value="2.485"/>
      <inertia ixx="0.028" iyy="0.028" izz="0.055936595310797" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.195" length="0.085"/></geometry>
      <material name="segway_tyre"/>
    </visual>
  </link>
  <joint name="left_wheel_joint" type="fixed">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.25 0" rpy="-1.5707963 0 0"/>
  </joint>

  <link name="right_wheel">
    <inertial>
      <mass value="2.485"/>
      <inertia ixx="0.028" iyy="0.028" izz="0.055936595310797" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.195" length="0.085"/></geometry>
      <material name="segway_tyre"/>
    </visual>
  </link>
  <joint name="right_wheel_joint" type="fixed">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.25 0" rpy="-1.5707963 0 0"/>
  </joint>
</robot>
