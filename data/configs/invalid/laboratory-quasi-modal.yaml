# expect: the quasi-modal form runs in free space
# Mistake: the quasi-modal form in the laboratory (there first_order integrates the linearised
# equations in the reduced coordinates of the nonlinear model).
model: ../../models/scole.yaml
environment:
  type: laboratory
simulation:
  equations: quasi_modal
  duration: 1.0
