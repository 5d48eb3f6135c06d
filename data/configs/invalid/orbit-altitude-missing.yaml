# expect: altitude
# Mistake: an orbit without its altitude.
model: ../../models/scole.yaml
environment:
  type: orbit
