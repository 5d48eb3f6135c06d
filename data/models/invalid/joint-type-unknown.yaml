# Broken model for data/configs/invalid/model-joint-type-unknown.yaml: joint type 'ball' (clamp, pin or universal).
name: tiny hanging boom
units: SI
points:
  A: [0, 0, -0.5]
  T: [0, 0, -2.5]
  B: [0, 0, 0.5]
  ceiling: [0, 0, 3.5]
sections:
  tube: {EA: 7.0e7, EI: 1.0e4, GJ: 8.0e3, mass_per_length: 1.0, Ixx_per_m: 1.0e-3}
  wire: {EA: 2.0e6, EI: 1.0, GJ: 1.0, mass_per_length: 0.05, Ixx_per_m: 1.0e-5}
bodies:
  - name: hub
    mass: 10
    center_of_mass: [0, 0, 0]
    inertia: {xx: 1, yy: 1, zz: 1}
    attached: [A]
members:
  - {name: boom, from: A, to: T, section: tube, elements: 4}
  - {name: cable, from: ceiling, to: B, section: wire, elements: 4}
suspension:
  members: [cable]
  support: {point: ceiling, type: clamp}
  joint: {point: B, body: hub, type: ball, free_rotations: [x, y], yaw_swivel: true}
  placement: level
  joint_height: 0.5
