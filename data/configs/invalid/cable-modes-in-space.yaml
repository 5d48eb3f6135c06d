# expect: only used in the laboratory environment
# Mistake: cable modes for a spacecraft without its cable.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: nonlinear
  cable_modes: 4
  duration: 1.0
