# expect: key 'output.loads[0].name': a station's name labels its output columns (got 'mast root'
# Mistake: a station name with a space (it labels history.csv columns).
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  loads:
    - {name: mast root, member: mast_upper, at: 0}
