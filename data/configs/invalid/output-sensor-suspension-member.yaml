# expect: key 'output.sensors[0].member': the suspension's members carry no sensor (got 'cable'
# Mistake: a station on the laboratory cable (not part of the flying structure).
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  sensors:
    - {name: mid, member: cable, at: 0.5}
