# expect: unknown point
# Mistake: a thruster at a point the model does not name.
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
        - {point: mast_tip, force: y}
