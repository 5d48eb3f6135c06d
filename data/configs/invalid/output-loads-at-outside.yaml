# expect: key 'output.loads[0].at'
# Mistake: a station beyond the member's end (at is a fraction of its length).
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  loads:
    - {name: root, member: mast_upper, at: 1.5}
