# expect: turns the article about the joint
# Mistake: a laboratory slew about the centre of mass (the article hangs from B).
model: ../../models/scole.yaml
environment:
  type: laboratory
simulation:
  equations: nonlinear
  duration: 1.0
maneuver:
  type: cycloid
  axis: z
  angle_deg: 10
  duration: 2.0
