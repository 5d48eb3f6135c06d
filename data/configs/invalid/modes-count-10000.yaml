# expect: key 'modes.count': out of range (got '10000'
# Mistake: more modes than allowed (1 to 500).
model: ../../models/scole.yaml
environment:
  type: space
modes:
  count: 10000
