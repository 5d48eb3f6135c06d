# expect: key 'output.sensors[0].measure': not an allowed value (got 'jerk'
# Mistake: a quantity sensors do not measure.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  sensors:
    - {name: hub, point: H, measure: [displacement, jerk]}
