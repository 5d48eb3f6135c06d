# expect: consistent stiffening is built for the free-space first-order equations
# Mistake: consistent stiffening asked of the laboratory equations.
model: ../../models/scole.yaml
environment:
  type: laboratory
simulation:
  equations: first_order
  stiffening: consistent
  duration: 1.0
