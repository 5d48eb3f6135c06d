# expect: key 'environment.type': expected a string (got 'a map'
# Mistake: a map for the environment type.
model: ../../models/scole.yaml
environment:
  type: {name: space}
