# expect: not a physical inertia matrix (principal moments must be >= 0 and satisfy the triangle inequality) (got 'principal moments 1.000000, 1.000000, 2.500000'
# Mistake: in the model file: principal moments 1, 1, 2.5 break I1 + I2 >= I3 far beyond 0.1 %.
model: ../../models/invalid/inertia-triangle.yaml
environment:
  type: space
