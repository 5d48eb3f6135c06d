# expect: key 'output.pointing[0].direction': zero direction (got '[0, 0, 0]'
# Mistake: a line of sight along the zero vector.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  pointing:
    - {name: boresight, point: H, direction: [0, 0, 0]}
