# expect: key 'members[0].length': unknown key
# Mistake: in the model file: a member with a key 'length' the format does not have.
model: ../../models/invalid/member-unknown-key.yaml
environment:
  type: space
