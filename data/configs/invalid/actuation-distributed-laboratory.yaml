# expect: forces on the appendage are built for free space
# Mistake: distributed actuation of the hanging article (its maneuver moment acts on the body).
model: ../../models/scole.yaml
environment:
  type: laboratory
maneuver:
  type: cycloid
  axis: z
  angle_deg: 10
  duration: 2.0
  about: B
simulation:
  equations: nonlinear
  duration: 3.0
actuation:
  schemes:
    - {name: distributed, type: distributed}
