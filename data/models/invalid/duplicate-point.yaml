# Broken model for ../duplicate-point.yaml: point T defined twice (the second is ignored today).
name: duplicate point
units: SI
points:
  A: [0, 0, -0.5]
  T: [0, 0, -2.5]
  T: [0, 0, -4.5]
sections:
  tube: {EA: 7.0e7, EI: 1.0e4, GJ: 8.0e3, mass_per_length: 1.0, Ixx_per_m: 1.0e-3}
bodies:
  - {name: hub, mass: 10, center_of_mass: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}, attached: [A]}
members:
  - {name: boom, from: A, to: T, section: tube, elements: 4}
