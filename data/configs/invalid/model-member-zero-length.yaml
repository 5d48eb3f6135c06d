# expect: key 'members[2].to': the member has zero length (got 'M_copy'
# Mistake: in the model file: a member between two distinct points at the same place.
model: ../../models/invalid/member-zero-length.yaml
environment:
  type: space
