# expect: key 'modes.count': expected an integer (got '2.5'
# Mistake: a fraction for a count.
model: ../../models/scole.yaml
environment:
  type: space
modes:
  count: 2.5
