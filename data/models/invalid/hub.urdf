<!-- A valid URDF (a 10-kg hub and the attachment point A), used by the broken models
     data/models/invalid/urdf-*.yaml whose mistake is in the YAML. -->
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
</robot>
