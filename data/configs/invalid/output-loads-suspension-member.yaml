# expect: key 'output.loads[0].member': the suspension's members carry no load station (got 'cable'
# Mistake: a load station on the laboratory cable.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  loads:
    - {name: c, member: cable, at: 0.5}
