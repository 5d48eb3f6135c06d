# expect: models/invalid/no-such.urdf: cannot open the URDF file
# Mistake: in the model file: rigid_parts.urdf names a file that does not exist.
model: ../../models/invalid/urdf-file-missing.yaml
environment:
  type: space
