# expect: key 'members[0].elements': out of range (got '0'
# Mistake: in the model file: a member with zero elements.
model: ../../models/invalid/member-elements-zero.yaml
environment:
  type: space
