<?xml version="1.0"?>
<!-- TurtleBot 2 (Kobuki base): the robot simulator_node drives with the PID.
     Dimensions and masses from /work/shared/reference/robot_models.md section 3.1 (Kobuki column):
     wheel radius 0.035 m, wheel width 0.0206 m, wheel separation 0.23 m (joints at y = +-0.115 m),
     base a cylinder of radius 0.175 m, height 0.09 m and mass 2.4 kg (I_xx = I_yy = 0.019995,
     I_zz = 0.03675 kg m^2). The TurtleBot 2 stack above the base (one plate here) is schematic.
     base_link is the axle midpoint (x forward, z up), the frame the simulators publish as
     robot_<id>/base_link; every joint is fixed (robot_state_publisher sends them on /tf_static). -->
<robot name="turtlebot">
  <material name="kobuki_base"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="kobuki_plate"><color rgba="0.85 0.55 0.15 1"/></material>
  <material name="kobuki_tyre"><color rgba="0.05 0.05 0.05 1"/></material>

  <link name="base_link"/>

  <link name="base">
    <inertial>
      <origin xyz="0 0 0.02"/>
      <mass value="2.4"/>
      <inertia ixx="0.019995" iyy="0.019995" izz="0.03675" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02"/>
      <geometry><cylinder radius="0.175" length="0.09"/></geometry>
      <material name="kobuki_base"/>
    </visual>
    <!-- front marker, so the heading reads -->
    <visual>
      <origin xyz="0.12 0 0.068"/>
      <geometry><box size="0.05 0.10 0.006"/></geometry>
      <material name="kobuki_plate"/>
    </visual>
    <!-- TurtleBot 2 plate (schematic) on four standoffs -->
    <visual>
      <origin xyz="0 0 0.25"/>
      <geometry><cylinder radius="0.16" length="0.01"/></geometry>
      <material name="kobuki_plate"/>
    </visual>
    <visual>
      <origin xyz="0.09 0.09 0.16"/>
      <geometry><cylinder radius="0.006" length="0.18"/></geometry>
      <material name="kobuki_base"/>
    </visual>
    <visual>
      <origin xyz="-0.09 0.09 0.16"/>
      <geometry><cylinder radius="0.006" length="0.18"/></geometry>
      <material name="kobuki_base"/>
    </visual>
    <visual>
      <origin xyz="0.09 -0.09 0.16"/>
      <geometry><cylinder radius="0.006" length="0.18"/></geometry>
      <material name="kobuki_base"/>
    </visual>
    <visual>
      <origin xyz="-0.09 -0.09 0.16"/>
      <geometry><cylinder radius="0.006" length="0.18"/></geometry>
      <material name="kobuki_base"/>
    </visual>
  </link>
  <joint name="base_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base"/>
  </joint>

  <link name="left_wheel">
    <visual>
      <geometry><cylinder radius="0.035" length="0.0206"/></geometry>
      <material name="kobuki_tyre"/>
    </visual>
  </link>
  <joint name="left_wheel_joint" type="fixed">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.115 0" rpy="-1.5707963 0 0"/>
  </joint>

  <link name="right_wheel">
    <visual>
      <geometry><cylinder radius="0.035" length="0.0206"/></geometry>
      <material name="kobuki_tyre"/>
    </visual>
  </link>
  <joint name="right_wheel_joint" type="fixed">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.115 0" rpy="-1.5707963 0 0"/>
  </joint>
</robot>
