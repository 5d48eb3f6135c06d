# expect: key 'output.sensors[0].frame': not an allowed value (got 'lvlh'
# Mistake: axes the sensors do not report in.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  sensors:
    - {name: hub, point: H, frame: [lvlh]}
