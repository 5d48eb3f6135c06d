# expect: key 'sections.tube.EA': must be positive (got '0'
# Mistake: in the model file: an axial stiffness of zero.
model: ../../models/invalid/section-ea-zero.yaml
environment:
  type: space
