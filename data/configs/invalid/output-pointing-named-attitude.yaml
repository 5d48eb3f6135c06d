# expect: key 'output.pointing[0].name': the attitude's columns have this name (got 'attitude'
# Mistake: a line of sight named 'attitude' (its 'attitude error' columns are the reference body's).
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: quasi_modal
  duration: 1.0
output:
  plots: false
  pointing:
    - {name: attitude, point: H, direction: z}
