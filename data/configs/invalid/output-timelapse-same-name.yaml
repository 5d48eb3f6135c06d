# expect: key 'output.timelapse.times': two instants give the same picture name (got 't1.000'
# Mistake: two time-lapse instants that print alike to 3 decimals (the pictures are named
# timelapse-<scheme>-t<time>.png): an input error before the run, not a lost picture after it.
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
  modes: 20
output:
  timelapse:
    times: [0.0, 1.0, 1.0002]
