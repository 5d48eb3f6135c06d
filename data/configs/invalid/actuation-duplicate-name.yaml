# expect: duplicate scheme name
# Mistake: two schemes with the same name (their results would collide in summary.json).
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
    - {name: a, type: shuttle}
    - {name: a, type: distributed}
