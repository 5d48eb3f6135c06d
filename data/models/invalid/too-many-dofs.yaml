# Too large a model for data/configs/invalid/model-too-many-dofs.yaml: every key in range
# (elements 1 to 1000, refinement 1 to 64), the whole 6 x (4 + 1002 x 64) = 384 792 DOFs.
name: long boom
units: SI
mesh:
  refinement: 64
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
    inertia: {xx: 1, yy: 1, zz: 1}
    attached: [A]
members:
  - {name: upper, from: A, to: M, section: tube, elements: 2}
  - {name: lower, from: M, to: T, section: tube, elements: 1000}
