# expect: key 'bodies': at least one rigid body is needed
# Mistake: in the model file: no rigid body at all.
model: ../../models/invalid/no-bodies.yaml
environment:
  type: space
