# expect: key 'bodies[0].inertia': not a physical inertia matrix
# Mistake: in the model file: an inertia matrix with a negative principal moment (xy too large).
model: ../../models/invalid/inertia-not-psd.yaml
environment:
  type: space
