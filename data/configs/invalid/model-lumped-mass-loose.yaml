# expect: lumped mass 'stray' sits on a point no appendage member reaches
# Mistake: in the model file: a lumped mass, not on the body, at a point no member reaches (O).
model: ../../models/invalid/lumped-mass-loose.yaml
environment:
  type: space
