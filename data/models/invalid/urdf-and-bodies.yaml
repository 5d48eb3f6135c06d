# Broken model for data/configs/invalid/model-urdf-and-bodies.yaml: the reference body is given both under bodies and by rigid_parts.urdf.
name: tiny boom
units: SI
rigid_parts:
  urdf: hub.urdf
  attached: [A]
points:
  T: [0, 0, -2.5]
sections:
  tube: {EA: 7.0e7, EI: 1.0e4, GJ: 8.0e3, mass_per_length: 1.0, Ixx_per_m: 1.0e-3}
members:
  - {name: boom, from: A, to: T, section: tube, elements: 2}
bodies:
  - {name: hub, mass: 10, center_of_mass: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}, attached: [A]}
