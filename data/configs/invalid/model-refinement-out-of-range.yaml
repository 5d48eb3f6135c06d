# expect: key 'mesh.refinement': out of range (got '65'
# Mistake: in the model file: mesh.refinement above 64.
model: ../../models/invalid/refinement-out-of-range.yaml
environment:
  type: space
