# expect: key 'output.sensors[0].at': outside the member (got '1.5'
# Mistake: a station beyond the member's end (at is a fraction of its length).
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  sensors:
    - {name: beyond, member: mast_upper, at: 1.5}
