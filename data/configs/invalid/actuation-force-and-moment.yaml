# expect: either 'force' or 'moment'
# Mistake: one actuator given both a force and a moment.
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
    - name: ten
      type: discrete
      shuttle_actuators: true
      actuators:
        - {point: T, force: y, moment: x}
