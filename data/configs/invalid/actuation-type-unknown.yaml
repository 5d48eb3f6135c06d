# expect: key 'actuation.schemes[0].type': not an allowed value (got 'thrusters'
# Mistake: a scheme type that does not exist (shuttle, distributed, discrete).
model: ../../models/scole.yaml
environment:
  type: space
maneuver:
  type: bang_bang
  axis: x
  angle_deg: 30
  max_moment: 20
  about: B
simulation:
  equations: quasi_modal
  duration: 3.0
actuation:
  schemes:
    - {name: jets, type: thrusters}
