# expect: the first-order equations run in free space
# Mistake: the first-order equations in the laboratory (not there yet: only the nonlinear ones).
model: ../../models/scole.yaml
environment:
  type: laboratory
simulation:
  equations: first_order
  duration: 1.0
