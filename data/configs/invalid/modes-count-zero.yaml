# expect: key 'modes.count': out of range (got '0'
# Mistake: zero modes.
model: ../../models/scole.yaml
environment:
  type: space
modes:
  count: 0
