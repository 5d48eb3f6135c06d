# NASA SCOLE laboratory article (Meirovitch & Quinn 1987, Sec. VIII), in ft-slug-s.
# Geometry reconstructed in docs/scole-geometry.md from the paper's own mass data
# (its Fig. 3 is lost). Status of each number: [C] stated in the paper, [I] inferred by a fit to
# the paper's mass properties and zero-gravity frequencies, [G] guessed.
# Frame x0 y0 z0: origin O at the plate's centre of mass, x0 toward the CMG end, z0 up.
name: SCOLE
units: ft-slug-s
description: >
  Shuttle plate (rigid) with two weight stacks and a CMG, a 10-ft steel mast below it, a
  hexagonal aluminium antenna grid at the mast tip; in the laboratory it hangs from an 11-ft
  steel cable through a universal joint at B.
mesh:
  refinement: 1          # multiplies every member's element count (convergence studies)

points:
  O:       [0, 0, 0]                      # [C] plate centre of mass, frame origin
  stack1:  [-0.8177, -1.5312, 1.4895]     # [C] Table 2
  stack2:  [-0.8021, 1.5625, 1.4895]      # [C] Table 2
  cmg:     [3.0938, -0.0625, 0.6615]      # [C] Table 2
  A:       [-0.1539, 0.0116, -0.375]      # [C] Table 3, mast attachment
  X:       [-0.1539, 0.0116, -9.875]      # [I/G] extra 0.0213 slug, 0.5 ft above the tip
  T:       [-0.1539, 0.0116, -10.375]     # [I] mast tip = antenna vertex V0
  H:       [0.8461, 1.743651, -10.375]    # [I] antenna hub = T + (1, sqrt 3, 0)
  V1:      [1.846100, 0.011600, -10.375]  # [I] V_k = H + 2 (cos(240+60k), sin(240+60k), 0)
  V2:      [2.846100, 1.743651, -10.375]
  V3:      [1.846100, 3.475702, -10.375]
  V4:      [-0.153900, 3.475702, -10.375]
  V5:      [-1.153900, 1.743651, -10.375]
  B:       [-0.1546, 0.0104, 0.4937]      # [C] Table 3, universal joint (see suspension.placement)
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

bodies:
  - name: shuttle
    mass: 13.85                            # [C] steel plate
    center_of_mass: [0, 0, 0]              # [C] 2.6708 ft from the rear
    inertia: {xx: 10.917, yy: 39.747, zz: 50.685}   # [I] fitted to the diagonal of I_B
    attached: [A]

lumped_masses:
  - {name: stack1, point: stack1, mass: 4.3478, body: shuttle}   # [C] Table 2
  - {name: stack2, point: stack2, mass: 4.3478, body: shuttle}   # [C] Table 2
  - {name: cmg,    point: cmg,    mass: 1.0640, body: shuttle}   # [C] Table 2
  - {name: mast_extra, point: X, mass: 0.0213}   # [I] 23.884 total minus the listed masses

reference_body: shuttle

suspension:                  # laboratory only (Sec. III); ignored in space and orbit
  members: [cable]
  support: {point: ceiling, type: clamp}
  # [C] universal joint, x0 and y0 free; [I] yaw free too (Table 4 mode 1 = 0 Hz, Eq. 20b
  # shares translations only)
  joint: {point: B, body: shuttle, type: universal, free_rotations: [x, y], yaw_swivel: true}
  # 'level': B straight above the model's own sagged centre of mass, joint_height above it, so
  # the plate hangs level as the paper says; 'as_given' hangs from Table 3's B (tilted).
  placement: level
  joint_height: 0.012        # [C] Table 3: universal joint z minus true mass center z
