# expect: key 'output.loads[0].member': unknown member (got 'mast'
# Mistake: a load station on a member the model does not have.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  loads:
    - {name: root, member: mast, at: 0}
