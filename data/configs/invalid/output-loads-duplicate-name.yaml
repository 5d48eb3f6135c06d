# expect: key 'output.loads[1].name': duplicate sensor, pointing or load station name (got 'root'
# Mistake: two stations with one name (their columns would collide).
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  loads:
    - {name: root, member: mast_upper, at: 0}
    - {name: root, member: mast_lower, at: 1}
