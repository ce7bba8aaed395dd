<?xml version="1.0"?>
<!-- A portal gantry of three prismatic axes, for tests/exchange/urdf_test.cpp. Its structure is that
     of the gantry of NTNU's robot lab as its URDF describes it (github.com/ivareri/ntnu_robotlab,
     gantry_support/urdf/gantry.urdf at commit 7ffdbe4a295ef1055e6bcbad1ed37ed4af66a580, exported
     from a CAD model): a fixed, turned base, a leg travelling along its frame's -z, a trolley and an
     arm in frames turned by roll and pitch, full inertia tensors, a tool flange fixed to the arm.
     That file declares a BSD licence but carries no licence text, so none of it is copied here:
     the masses, inertias and offsets below are this project's own. -->
<robot name="portal gantry">
  <link name="root"/>

  <joint name="base_mount" type="fixed">
    <parent link="root"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>

  <!-- the portal frame: it rests on the floor and loads no axis -->
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="400"/>
      <inertia ixx="300" ixy="0" ixz="0" iyy="2900" iyz="0" izz="3100"/>
    </inertial>
  </link>

  <joint name="leg" type="prismatic">
    <parent link="base"/>
    <child link="leg"/>
    <origin xyz="-2.4 -0.05 0.8" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="1.5" effort="6000" velocity="1.5"/>
  </joint>

  <link name="leg">
    <inertial>
      <origin xyz="0 0.11 -0.07" rpy="0 0 0"/>
      <mass value="850"/>
      <inertia ixx="1700" ixy="0.4" ixz="-2.5" iyy="6900" iyz="-12" izz="5400"/>
    </inertial>
  </link>

  <joint name="trolley" type="prismatic">
    <parent link="leg"/>
    <child link="trolley"/>
    <origin xyz="-1.25 2.35 -0.45" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="4.5" effort="4000" velocity="2"/>
  </joint>

  <link name="trolley">
    <inertial>
      <origin xyz="0.02 -0.25 0.04" rpy="0.1 -0.2 0.3"/>
      <mass value="120"/>
      <inertia ixx="16" ixy="1.5" ixz="1.8" iyy="10" iyz="0.9" izz="14"/>
    </inertial>
  </link>

  <joint name="arm" type="prismatic">
    <parent link="trolley"/>
    <child link="arm"/>
    <origin xyz="-0.15 -0.62 -0.05" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="0" effort="3000" velocity="1"/>
  </joint>

  <link name="arm">
    <inertial>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <mass value="90"/>
      <inertia ixx="70" ixy="-0.4" ixz="-0.01" iyy="70" iyz="0" izz="1.1"/>
    </inertial>
  </link>

  <joint name="tool_mount" type="fixed">
    <parent link="arm"/>
    <child link="tool"/>
    <origin xyz="-0.03 0 -1.35" rpy="3.141592653589793 0 0"/>
  </joint>

  <link name="tool">
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <mass value="25"/>
      <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.25" iyz="0" izz="0.15"/>
    </inertial>
  </link>
</robot>
