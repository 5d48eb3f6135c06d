# expect: key 'members[1].name': duplicate member name (got 'upper'
# Mistake: in the model file: two members called 'upper'.
model: ../../models/invalid/member-duplicate-name.yaml
environment:
  type: space
