# expect: key 'output.sensors[0].point': unknown point (got 'tip'
# Mistake: a sensor at a point the model does not name.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  sensors:
    - {name: tip, point: tip}
