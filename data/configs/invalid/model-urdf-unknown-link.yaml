# expect: key 'rigid_parts.attached[1]': unknown point (got 'C'; allowed: a name under 'points' or a link of
# Mistake: in the model file: rigid_parts.attached names 'C', neither a point nor a link of the URDF.
model: ../../models/invalid/urdf-unknown-link.yaml
environment:
  type: space
