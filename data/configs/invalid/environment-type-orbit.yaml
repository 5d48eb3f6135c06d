# expect: not an allowed value
# Mistake: 'orbit', which is not implemented yet.
model: ../../models/scole.yaml
environment:
  type: orbit
