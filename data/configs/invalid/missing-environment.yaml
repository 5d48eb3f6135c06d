# expect: key 'environment': missing required key
# Mistake: no environment.
model: ../../models/scole.yaml
modes:
  count: 10
