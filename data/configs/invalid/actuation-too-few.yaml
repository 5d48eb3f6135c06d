# expect: rank 3 of 6
# Mistake: three torquers alone cannot make the force a roll about B needs.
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
    - name: torquers
      type: discrete
      actuators:
        - {moment: x}
        - {moment: y}
        - {moment: z}
