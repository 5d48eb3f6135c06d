# expect: key 'output.sensors[0]': a sensor sits at a point or at a station of a member
# Mistake: a sensor given both a point and a member station.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  sensors:
    - {name: both, point: T, member: mast_upper, at: 0.5}
