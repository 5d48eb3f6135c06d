# expect: a key must be a plain name
# Mistake: a flow sequence used as a map key.
model: ../../models/scole.yaml
environment:
  type: space
[count, 10]: modes
