# expect: key 'points.A': point given twice: under 'points' and as a link of
# Mistake: in the model file: point A is given under points and as a link of the URDF.
model: ../../models/invalid/urdf-point-twice.yaml
environment:
  type: space
