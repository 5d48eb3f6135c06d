# expect: key 'output.sensors[0].at': 'at' is the station along a member (got '0.5'
# Mistake: a fraction given with a point (it has no effect).
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  sensors:
    - {name: hub, point: H, at: 0.5}
