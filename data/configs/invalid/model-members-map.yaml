# expect: key 'members': expected a list (got 'a map'
# Mistake: in the model file: 'members' written as a map instead of a list.
model: ../../models/invalid/members-map.yaml
environment:
  type: space
