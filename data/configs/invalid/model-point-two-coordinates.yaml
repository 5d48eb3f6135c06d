# expect: key 'points.T': expected three numbers
# Mistake: in the model file: a point with two coordinates.
model: ../../models/invalid/point-two-coordinates.yaml
environment:
  type: space
