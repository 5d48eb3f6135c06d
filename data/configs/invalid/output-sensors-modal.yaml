# expect: key 'output.sensors': sensors, lines of sight and member loads are sampled along a simulation run
# Mistake: sensors in the modal analysis (a scenario without a simulation section).
model: ../../models/scole.yaml
environment:
  type: space
output:
  sensors:
    - {name: hub, point: H}
