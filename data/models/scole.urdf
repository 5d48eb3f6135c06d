<?xml version="1.0"?>
<!-- The rigid parts of the NASA SCOLE laboratory article (Meirovitch & Quinn 1987, Sec. VIII):
     the shuttle plate, its two weight stacks and the CMG, and the points where the mast and the
     cable's universal joint attach. Read by scole-urdf.yaml (rigid_parts.urdf); the flexible
     parts (mast, antenna, cable) stay in the YAML.

     SI, as URDF is by definition: the numbers of scole.yaml converted exactly with
     1 ft = 0.3048 m and 1 slug = 14.5939029372 kg (0.45359237 kg x 9.80665 m/s^2 / 0.3048 m),
     1 slug ft^2 = 1.35581794833 kg m^2. Lengths are exact decimals; masses and inertias have 15
     significant digits. Status of each number as in scole.yaml: [C] stated in the paper, [I]
     inferred, [G] guessed.

     Frame: the root link 'shuttle' carries the body frame x0 y0 z0: origin O at the plate's
     centre of mass, x0 toward the CMG end, z0 up. Inertia entries are those of the inertia
     matrix (ixy = -sum m x y), as everywhere in URDF. -->
<robot name="scole">

  <link name="shuttle">
    <inertial>
      <!-- [C] 13.85 slug steel plate, its centre of mass at O -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="202.125555680308"/>
      <!-- [I] 10.917, 39.747, 50.685 slug ft^2, fitted to the diagonal of I_B -->
      <inertia ixx="14.8014645419339" ixy="0" ixz="0" iyy="53.8896959923282" iyz="0" izz="68.719632711177"/>
    </inertial>
    <visual>
      <!-- [G] for pictures only: a trapezoid 5.97 ft long, 3.86 ft wide at the rear, 2.01 ft at
           the front, 0.62 in thick. The mesh is in ft; the scale makes it metres. -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="shuttle-plate.obj" scale="0.3048 0.3048 0.3048"/>
      </geometry>
    </visual>
  </link>

  <!-- Lumped masses on the plate, [C] Table 2: links with an <inertial> (a point mass: zero
       inertia) and no geometry, placed by their fixed joint's origin. -->
  <link name="stack1">
    <inertial>
      <mass value="63.4513711903858"/>  <!-- 4.3478 slug -->
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="shuttle_to_stack1" type="fixed">
    <parent link="shuttle"/>
    <child link="stack1"/>
    <origin xyz="-0.24923496 -0.46670976 0.4539996" rpy="0 0 0"/>  <!-- (-0.8177, -1.5312, 1.4895) ft -->
  </joint>

  <link name="stack2">
    <inertial>
      <mass value="63.4513711903858"/>  <!-- 4.3478 slug -->
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="shuttle_to_stack2" type="fixed">
    <parent link="shuttle"/>
    <child link="stack2"/>
    <origin xyz="-0.24448008 0.47625 0.4539996" rpy="0 0 0"/>  <!-- (-0.8021, 1.5625, 1.4895) ft -->
  </joint>

  <link name="cmg">
    <inertial>
      <mass value="15.5279127251876"/>  <!-- 1.0640 slug -->
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="shuttle_to_cmg" type="fixed">
    <parent link="shuttle"/>
    <child link="cmg"/>
    <origin xyz="0.94299024 -0.01905 0.2016252" rpy="0 0 0"/>  <!-- (3.0938, -0.0625, 0.6615) ft -->
  </joint>

  <!-- Attachment points: links without <inertial>; each gives a point named after the link. -->
  <link name="A"/>  <!-- [C] Table 3: the mast root -->
  <joint name="shuttle_to_A" type="fixed">
    <parent link="shuttle"/>
    <child link="A"/>
    <origin xyz="-0.04690872 0.00353568 -0.1143" rpy="0 0 0"/>  <!-- (-0.1539, 0.0116, -0.375) ft -->
  </joint>

  <link name="B"/>  <!-- [C] Table 3: the universal joint (moved by suspension.placement: level) -->
  <joint name="shuttle_to_B" type="fixed">
    <parent link="shuttle"/>
    <child link="B"/>
    <origin xyz="-0.04712208 0.00316992 0.15047976" rpy="0 0 0"/>  <!-- (-0.1546, 0.0104, 0.4937) ft -->
  </joint>

</robot>
