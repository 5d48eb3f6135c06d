# expect: key 'model': expected a string (got 'a list'
# Mistake: a list of model files for a string.
model: [../../models/scole.yaml, ../../models/scole.yaml]
environment:
  type: space
