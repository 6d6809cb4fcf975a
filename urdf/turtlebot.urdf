<?xml version="1.0"?>
<!-- TurtleBot3 Burger: the turtlebot simulator_node drives with the PID (launch_scripts/config/
     turtlebot.yaml). Dimensions and masses from /work/shared/reference/robot_models.md section
     3.1 (Burger column): wheel radius 0.033 m, wheel width 0.018 m, wheel separation 0.160 m
     (joints at y = +-0.08 m), size 0.138 x 0.178 x 0.192 m, 1 kg in total (URDF masses: base
     0.82573504 kg, wheels 0.02849894 kg each, LDS 0.114 kg), ground clearance 0.010 m as in the
     physics model. The stacked plates are drawn as one box and the LDS as a cylinder (schematic).
     base_link is the axle midpoint (x forward, z up), the frame the simulators publish as
     robot_<id>/base_link; every joint is fixed (robot_state_publisher sends them on /tf_static). -->
<robot name="turtlebot">
  <material name="burger_body"><color rgba="0.20 0.20 0.22 1"/></material>
  <material name="burger_plate"><color rgba="0.85 0.55 0.15 1"/></material>
  <material name="burger_tyre"><color rgba="0.05 0.05 0.05 1"/></material>

  <link name="base_link"/>

  <link name="base">
    <inertial>
      <origin xyz="-0.01 0 0.073"/>
      <mass value="0.82573504"/>
      <inertia ixx="0.0047" iyy="0.0038" izz="0.0035" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <!-- plates and electronics: 0.138 x 0.178, from 0.010 m above the floor to 0.192 m -->
    <visual>
      <origin xyz="-0.01 0 0.068"/>
      <geometry><box size="0.138 0.178 0.162"/></geometry>
      <material name="burger_body"/>
    </visual>
    <!-- top plate, so the heading and the model read from above -->
    <visual>
      <origin xyz="-0.01 0 0.152"/>
      <geometry><box size="0.138 0.178 0.006"/></geometry>
      <material name="burger_plate"/>
    </visual>
  </link>
  <joint name="base_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base"/>
  </joint>

  <link name="lds">
    <inertial>
      <mass value="0.114"/>
      <inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.035" length="0.03"/></geometry>
      <material name="burger_tyre"/>
    </visual>
  </link>
  <joint name="lds_joint" type="fixed">
    <parent link="base_link"/>
    <child link="lds"/>
    <origin xyz="-0.01 0 0.144"/>
  </joint>

  <link name="left_wheel">
    <inertial>
      <mass value="0.02849894"/>
      <inertia ixx="0.00001" iyy="0.00001" izz="0.00002" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
      <material name="burger_tyre"/>
    </visual>
  </link>
  <joint name="left_wheel_joint" type="fixed">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.08 0" rpy="-1.5707963 0 0"/>
  </joint>

  <link name="right_wheel">
    <inertial>
      <mass value="0.02849894"/>
      <inertia ixx="0.00001" iyy="0.00001" izz="0.00002" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
      <material name="burger_tyre"/>
    </visual>
  </link>
  <joint name="right_wheel_joint" type="fixed">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.08 0" rpy="-1.5707963 0 0"/>
  </joint>
</robot>
