# expect: times must increase strictly
# Mistake: a maneuver table whose times do not increase.
model: ../../models/scole.yaml
environment:
  type: space
maneuver:
  type: table
  axis: x
  table: [[0, 0], [1, 5], [1, 20]]
simulation:
  equations: quasi_modal
