# expect: key 'members[1].elements': the model would have up to 384792 degrees of freedom
# Mistake: in the model file: every member in range, the model as a whole too large (a member
# of 1000 elements at mesh.refinement 64): refused before anything is built.
model: ../../models/invalid/too-many-dofs.yaml
environment:
  type: space
