# expect: key 'output.sensors[0]': a station along a member needs its fraction
# Mistake: a member station without its fraction.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  sensors:
    - {name: mid, member: mast_upper}
