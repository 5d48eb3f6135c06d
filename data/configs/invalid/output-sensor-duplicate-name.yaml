# expect: key 'output.pointing[0].name': duplicate sensor, pointing or load station name (got 'hub'
# Mistake: a line of sight named as a sensor (their columns would collide).
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  sensors:
    - {name: hub, point: H}
  pointing:
    - {name: hub, point: H, direction: z}
