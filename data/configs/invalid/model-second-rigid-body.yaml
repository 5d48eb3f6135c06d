# expect: key 'bodies[1]': only one rigid body (the reference body) is supported
# Mistake: in the model file: a second rigid body (only the reference body is supported).
model: ../../models/invalid/second-rigid-body.yaml
environment:
  type: space
