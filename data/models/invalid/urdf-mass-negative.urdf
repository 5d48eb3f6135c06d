<!-- Broken URDF for data/models/invalid/urdf-mass-negative.yaml: the lumped mass tip_mass has a negative mass. -->
<robot name="tiny hub">
  <link name="hub">
    <inertial>
      <mass value="10"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <link name="A"/>
  <joint name="hub_to_A" type="fixed">
    <parent link="hub"/>
    <child link="A"/>
    <origin xyz="0 0 -0.5"/>
  </joint>
  <link name="tip_mass">
    <inertial>
      <mass value="-0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="hub_to_tip_mass" type="fixed">
    <parent link="hub"/>
    <child link="tip_mass"/>
    <origin xyz="0 0 0.2"/>
  </joint>
</robot>
