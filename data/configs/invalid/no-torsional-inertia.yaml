# expect: Ixx_per_m
# Mistake: a section without Ixx_per_m (the torsion DOFs would carry no mass).
model: ../../models/invalid/no-torsional-inertia.yaml
environment:
  type: space
modes:
  count: 500
