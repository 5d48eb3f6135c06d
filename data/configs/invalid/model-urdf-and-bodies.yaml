# expect: key 'bodies': the reference body is given twice
# Mistake: in the model file: the reference body is given both under bodies and by rigid_parts.urdf.
model: ../../models/invalid/urdf-and-bodies.yaml
environment:
  type: space
