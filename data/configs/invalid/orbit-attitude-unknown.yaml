# expect: not an allowed value
# Mistake: an attitude the program does not know.
model: ../../models/scole.yaml
environment:
  type: orbit
  altitude: 1.0e6
  attitude: sun-pointing
