# expect: key 'output.loads[0].at': missing required key
# Mistake: a station without its place along the member.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  loads:
    - {name: root, member: mast_upper}
