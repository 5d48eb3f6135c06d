# Broken model for data/configs/invalid/model-urdf-too-deep.yaml: its URDF nests XML elements 101 deep (at most 100).
name: tiny boom
units: SI
rigid_parts:
  urdf: urdf-too-deep.urdf
  attached: [A]
points:
  T: [0, 0, -2.5]
sections:
  tube: {EA: 7.0e7, EI: 1.0e4, GJ: 8.0e3, mass_per_length: 1.0, Ixx_per_m: 1.0e-3}
members:
  - {name: boom, from: A, to: T, section: tube, elements: 2}
