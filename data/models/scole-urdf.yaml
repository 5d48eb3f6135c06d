# The SCOLE model of scole.yaml with its rigid parts read from a URDF file: the shuttle plate,
# the two weight stacks, the CMG and the attachment points A and B are in scole.urdf (SI,
# converted here to ft-slug-s); the mast, the antenna, the extra mast mass and the cable are
# below, exactly as in scole.yaml. Both files give the same mass properties and frequencies
# (tests/io/urdf_test.cpp). Frame x0 y0 z0: the URDF's root link 'shuttle'.
name: SCOLE (rigid parts from URDF)
units: ft-slug-s
description: >
  Shuttle plate (rigid) with two weight stacks and a CMG, a 10-ft steel mast below it, a
  hexagonal aluminium antenna grid at the mast tip; in the laboratory it hangs from an 11-ft
  steel cable through a universal joint at B.

rigid_parts:
  urdf: scole.urdf       # relative to this file; gives points A, B, stack1, stack2, cmg
  attached: [A]          # member ends at A move with the plate

points:                                   # status as in scole.yaml
  O:       [0, 0, 0]                      # [C] plate centre of mass, frame origin
  X:       [-0.1539, 0.0116, -9.875]      # [I/G] extra 0.0213 slug, 0.5 ft above the tip
  T:       [-0.1539, 0.0116, -10.375]     # [I] mast tip = antenna vertex V0
  H:       [0.8461, 1.743651, -10.375]    # [I] antenna hub = T + (1, sqrt 3, 0)
  V1:      [1.846100, 0.011600, -10.375]  # [I] V_k = H + 2 (cos(240+60k), sin(240+60k), 0)
  V2:      [2.846100, 1.743651, -10.375]
  V3:      [1.846100, 3.475702, -10.375]
  V4:      [-0.153900, 3.475702, -10.375]
  V5:      [-1.153900, 1.743651, -10.375]
  ceiling: [-0.1546, 0.0104, 11.4937]     # [I] 11 ft straight above B

sections:                                 # [C] Table 1
  mast:    {EA: 3.9714e6, EI: 1648, GJ: 1263, mass_per_length: 0.01391, Ixx_per_m: 8.302e-4}
  antenna: {EA: 1.3397e6, EI: 557, GJ: 411.65, mass_per_length: 0.00475, Ixx_per_m: 8.327e-4}
  cable:   {EA: 3.3120e6, EI: 2.0, GJ: 8.0, mass_per_length: 0.01160, Ixx_per_m: 1.211e-4}

members:
  - {name: mast_upper, group: mast, from: A, to: X, section: mast, elements: 10}
  - {name: mast_lower, group: mast, from: X, to: T, section: mast, elements: 1}
  - {name: spoke0, group: antenna, from: H, to: T,  section: antenna, elements: 2}
  - {name: spoke1, group: antenna, from: H, to: V1, section: antenna, elements: 2}
  - {name: spoke2, group: antenna, from: H, to: V2, section: antenna, elements: 2}
  - {name: spoke3, group: antenna, from: H, to: V3, section: antenna, elements: 2}
  - {name: spoke4, group: antenna, from: H, to: V4, section: antenna, elements: 2}
  - {name: spoke5, group: antenna, from: H, to: V5, section: antenna, elements: 2}
  - {name: rim01, group: antenna, from: T,  to: V1, section: antenna, elements: 2}
  - {name: rim12, group: antenna, from: V1, to: V2, section: antenna, elements: 2}
  - {name: rim23, group: antenna, from: V2, to: V3, section: antenna, elements: 2}
  - {name: rim34, group: antenna, from: V3, to: V4, section: antenna, elements: 2}
  - {name: rim45, group: antenna, from: V4, to: V5, section: antenna, elements: 2}
  - {name: rim50, group: antenna, from: V5, to: T,  section: antenna, elements: 2}
  - {name: cable, group: cable, from: ceiling, to: B, section: cable, elements: 10}

lumped_masses:           # the plate's stacks and CMG are links of scole.urdf
  - {name: mast_extra, point: X, mass: 0.0213}   # [I] 23.884 total minus the listed masses

reference_body: shuttle  # the URDF's root link

suspension:                  # laboratory only (Sec. III); as in scole.yaml
  members: [cable]
  support: {point: ceiling, type: clamp}
  joint: {point: B, body: shuttle, type: universal, free_rotations: [x, y], yaw_swivel: true}
  placement: level
  joint_height: 0.012        # [C] Table 3: universal joint z minus true mass center z
