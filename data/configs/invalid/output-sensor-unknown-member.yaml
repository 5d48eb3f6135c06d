# expect: key 'output.sensors[0].member': unknown member (got 'boom'
# Mistake: a station on a member the model does not have.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  sensors:
    - {name: mid, member: boom, at: 0.5}
