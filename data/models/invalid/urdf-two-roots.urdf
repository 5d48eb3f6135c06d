<!-- Broken URDF for data/models/invalid/urdf-two-roots.yaml: link B hangs from no joint: two root links, which urdfdom rejects. -->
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
  <link name="B"/>
</robot>
