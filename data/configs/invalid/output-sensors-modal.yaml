# expect: key 'output.sensors': sensors and lines of sight are sampled along a simulation run
# Mistake: sensors in the modal analysis (a scenario without a simulation section).
model: ../../models/scole.yaml
environment:
  type: space
output:
  sensors:
    - {name: hub, point: H}
