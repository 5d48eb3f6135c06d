# expect: only used in the orbit environment
# Mistake: an altitude in free space.
model: ../../models/scole.yaml
environment:
  type: space
  altitude: 1.0e6
