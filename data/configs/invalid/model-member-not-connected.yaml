# expect: key 'members[2]': member is not connected to the reference body
# Mistake: in the model file: member 'loose' floats: no chain of members reaches the body.
model: ../../models/invalid/member-not-connected.yaml
environment:
  type: space
