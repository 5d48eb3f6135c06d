# expect: a translation has distance and max_force
# Mistake: a translation given an angle.
model: ../../models/scole.yaml
environment:
  type: space
maneuver:
  type: bang_bang
  motion: translation
  axis: y
  distance: 1.0
  angle_deg: 30
  max_force: 2.0
simulation:
  equations: quasi_modal
  duration: 3.0
