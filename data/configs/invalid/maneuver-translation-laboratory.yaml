# expect: translations are built for free space
# Mistake: translating the hanging article.
model: ../../models/scole.yaml
environment:
  type: laboratory
simulation:
  equations: first_order
  duration: 1.0
maneuver:
  type: bang_bang
  motion: translation
  axis: y
  distance: 1.0
  max_force: 2.0
  about: B
