# The minimal SI model of docs/model-format.md (a hub with one 2-m boom) slewed 10 degrees about
# the hub's x axis with the reference-body moment, its plots drawn: a small run with pictures
# (tests/cli/check_robust.py: a picture failure in a sweep is a warning in sweep.csv).
model: minimal-si-model.yaml
environment:
  type: space
maneuver:
  type: bang_bang
  axis: x
  angle_deg: 10
  max_moment: 2             # N m
  actuator_rate: 10         # 1/s
simulation:
  equations: quasi_modal
  modes: 10
  output_step: 0.02
output:
  plots: true
