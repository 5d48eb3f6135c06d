# expect: key 'members[1].reference': parallel to the member
# Mistake: in the model file: a local-y reference vector along the member axis.
model: ../../models/invalid/member-reference-parallel.yaml
environment:
  type: space
