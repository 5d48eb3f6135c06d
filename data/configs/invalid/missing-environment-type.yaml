# expect: key 'environment.type': missing required key
# Mistake: an environment without its type.
model: ../../models/scole.yaml
environment:
  gravity: standard
