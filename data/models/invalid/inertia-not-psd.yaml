# Broken model for data/configs/invalid/model-inertia-not-psd.yaml: an inertia matrix with a negative principal moment (xy too large).
name: tiny boom
units: SI
points:
  O: [0, 0, 0]
  A: [0, 0, -0.5]
  M: [0, 0, -1.5]
  T: [0, 0, -2.5]
sections:
  tube: {EA: 7.0e7, EI: 1.0e4, GJ: 8.0e3, mass_per_length: 1.0, Ixx_per_m: 1.0e-3}
bodies:
  - name: hub
    mass: 10
    center_of_mass: [0, 0, 0]
    inertia: {xx: 1, yy: 1, zz: 1, xy: 5}
    attached: [A]
members:
  - {name: upper, from: A, to: M, section: tube, elements: 2}
  - {name: lower, from: M, to: T, section: tube, elements: 2}
