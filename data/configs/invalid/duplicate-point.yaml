# expect: duplicate
# Mistake: in the model file, point 'T' is defined twice.
model: ../../models/invalid/duplicate-point.yaml
environment:
  type: space
