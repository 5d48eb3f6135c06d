# expect: not a closed orbit
# Mistake: a parabolic orbit.
model: ../../models/scole.yaml
environment:
  type: orbit
  altitude: 1.0e6
  eccentricity: 1.0
