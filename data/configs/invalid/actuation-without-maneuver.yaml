# expect: actuation schemes need a maneuver
# Mistake: actuation schemes but nothing to actuate.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 3.0
actuation:
  schemes:
    - {name: a, type: shuttle}
