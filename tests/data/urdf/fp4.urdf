<?xml version="1.0"?>
<!-- The GUDEL FP 4 reference of data/fp4.toml (its assumed masses and distances) as a URDF, for
     tests/exchange/urdf_test.cpp: axes X, Y, Z (prismatic) and C (revolute), one link per body of
     the reference, the link frames placed and turned unlike the world's (Y's frame turned 90 deg
     about Z, the column's 180 deg about X, the effector's and the object's inertial frames turned)
     so that the import has every transformation to undo. Rollers, drives, calculus centres and
     accelerations are not in URDF: the test completes them from data/fp4.toml. -->
<robot name="FP 4 reference">
  <link name="base"/>

  <joint name="X" type="prismatic">
    <parent link="base"/>
    <child link="beam"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="10" effort="8000" velocity="2"/>
  </joint>

  <!-- beam, two end carriages and two X drives: 600 kg, 30 mm ahead of O3, 250 mm above it -->
  <link name="beam">
    <inertial>
      <origin xyz="0.03 0 0" rpy="0 0 0"/>
      <mass value="600"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>

  <!-- the carriage's frame at O2 = (200, 1540, 200) mm, turned 90 deg about Z: its x is the world's Y -->
  <joint name="Y" type="prismatic">
    <parent link="beam"/>
    <child link="carriage"/>
    <origin xyz="0.2 1.54 -0.05" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.2" upper="0" effort="3000" velocity="2"/>
  </joint>

  <link name="carriage">
    <inertial>
      <origin xyz="-0.08 -0.1 0.15" rpy="0 0 0"/>
      <mass value="150"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>

  <!-- the column's frame at O1 = (400, 1600, 300) mm, upside down (turned 180 deg about X): it
       moves up along its own -z -->
  <joint name="Z" type="prismatic">
    <parent link="carriage"/>
    <child link="vertical"/>
    <origin xyz="0.06 -0.2 0.1" rpy="3.141592653589793 0 -1.5707963267948966"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="1.2" effort="2000" velocity="1.25"/>
  </joint>

  <link name="vertical">
    <inertial>
      <origin xyz="0.12 0 0.6" rpy="0 0 0"/>
      <mass value="90"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>

  <!-- the orientation system (axis 4's motor and gearbox) at C3 = (520, 1600, -1300) mm -->
  <joint name="orientation_mount" type="fixed">
    <parent link="vertical"/>
    <child link="orientation"/>
    <origin xyz="0.12 0 1.6" rpy="3.141592653589793 0 0"/>
  </joint>

  <link name="orientation">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>

  <joint name="C" type="revolute">
    <parent link="orientation"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="100" velocity="6.283185307179586"/>
  </joint>

  <!-- the adapter flange: a ring of 80 and 25 mm radii, 20 mm thick, 5 kg -->
  <link name="flange">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.008947916666666667" ixy="0" ixz="0" iyy="0.008947916666666667" iyz="0" izz="0.0175625"/>
    </inertial>
  </link>

  <joint name="effector_mount" type="fixed">
    <parent link="flange"/>
    <child link="effector"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>

  <!-- the gripper (30 kg body, two 5 kg fingers); its inertial frame turned 90 deg about X, so
       that its moments 0.3, 0.6, 0.3 kg*m^2 are the world's 0.3, 0.3, 0.6 -->
  <link name="effector">
    <inertial>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <mass value="40"/>
      <inertia ixx="0.3" ixy="0" ixz="0" iyy="0.6" iyz="0" izz="0.3"/>
    </inertial>
  </link>

  <joint name="object_mount" type="fixed">
    <parent link="effector"/>
    <child link="object"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
  </joint>

  <!-- the object: a steel cylinder of 100 mm radius, 324.4 mm long, 80 kg; its inertial frame
       turned 90 deg about Y, so that its axis moment 0.4 kg*m^2 is the world's Izz -->
  <link name="object">
    <inertial>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="80"/>
      <inertia ixx="0.4" ixy="0" ixz="0" iyy="0.9015690666666667" iyz="0" izz="0.9015690666666667"/>
    </inertial>
  </link>
</robot>
