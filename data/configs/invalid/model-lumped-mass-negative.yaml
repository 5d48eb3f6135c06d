# expect: key 'lumped_masses[0].mass': must be positive (got '-0.5'
# Mistake: in the model file: a lumped mass with a negative mass.
model: ../../models/invalid/lumped-mass-negative.yaml
environment:
  type: space
