# expect: key 'actuation.schemes[0].shuttle_actuators': the former name of body_actuators, which is given too
# Mistake: the six actuators on the reference body asked for under both names (shuttle_actuators
# is the former name of body_actuators, still read; one of them is enough).
model: ../../models/scole.yaml
environment:
  type: space
maneuver:
  type: bang_bang
  axis: x
  angle_deg: 30
  max_moment: 20
simulation:
  equations: quasi_modal
  modes: 20
actuation:
  schemes:
    - {name: ten, type: discrete, body_actuators: true, shuttle_actuators: true}
