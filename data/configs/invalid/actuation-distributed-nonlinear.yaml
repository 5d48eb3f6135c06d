# expect: free-space first-order equations
# Mistake: distributed actuation with the nonlinear equations (built for the first-order ones).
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
  equations: nonlinear
  duration: 3.0
actuation:
  schemes:
    - {name: distributed, type: distributed}
