# expect: key 'simulation.output_step': the run would have 1e+10 output rows
# Mistake: a duration of 1e8 s printed every 0.01 s: 1e10 rows (an int would wrap) can be held
# by no machine; refused when read, with what output_step would do.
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
  duration: 1.0e8
  output_step: 0.01
