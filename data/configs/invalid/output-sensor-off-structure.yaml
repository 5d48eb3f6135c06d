# expect: key 'output.sensors[0].point': the point is neither on the structure nor attached to the reference body (got 'ceiling'
# Mistake: a sensor at the ceiling support, which is not part of the flying structure.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  sensors:
    - {name: roof, point: ceiling}
