# expect: eigenvalues are those of the first-order equations
# Mistake: eigenvalues asked of the nonlinear equations.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: nonlinear
  duration: 1.0
  eigenvalues_at: [0.5]
