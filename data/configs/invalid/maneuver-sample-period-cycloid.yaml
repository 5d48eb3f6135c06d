# expect: discrete-time switching is a bang-bang option
# Mistake: a sampling period for a smooth profile.
model: ../../models/scole.yaml
environment:
  type: space
maneuver:
  type: cycloid
  axis: x
  angle_deg: 30
  duration: 3.0
  sample_period: 0.1
simulation:
  equations: quasi_modal
  duration: 3.0
