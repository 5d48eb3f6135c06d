# expect: key 'bodies[0].mass': must be positive (got '0'
# Mistake: in the model file: a rigid body of zero mass.
model: ../../models/invalid/body-mass-zero.yaml
environment:
  type: space
