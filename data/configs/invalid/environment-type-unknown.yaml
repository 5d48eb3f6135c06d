# expect: key 'environment.type': not an allowed value (got 'moon'
# Mistake: an environment type that does not exist.
model: ../../models/scole.yaml
environment:
  type: moon
