# expect: urdf-mass-negative.urdf:15: link 'tip_mass': <inertial><mass> must be positive (got '-0.5'; allowed: a mass > 0 [kg]
# Mistake: in the model file: the URDF link tip_mass has a negative mass.
model: ../../models/invalid/urdf-mass-negative.yaml
environment:
  type: space
