# expect: key 'sections.tube.EI': must be positive (got '-1'
# Mistake: in the model file: a negative bending stiffness.
model: ../../models/invalid/section-ei-negative.yaml
environment:
  type: space
