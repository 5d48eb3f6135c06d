<!-- Broken URDF for data/models/invalid/urdf-joint-not-fixed.yaml: A hangs from a continuous (rotating) joint; only fixed joints are allowed. -->
<robot name="tiny hub">
  <link name="hub">
    <inertial>
      <mass value="10"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <link name="A"/>
  <joint name="hub_to_A" type="continuous">
    <parent link="hub"/>
    <child link="A"/>
    <origin xyz="0 0 -0.5"/>
  </joint>
</robot>
