# expect: urdf-inertia-not-psd.urdf:3: link 'hub': <inertial><inertia> is not a physical inertia matrix (got 'principal moments -2
# Mistake: in the model file: the URDF root link has a non-physical inertia (ixy too large).
model: ../../models/invalid/urdf-inertia-not-psd.yaml
environment:
  type: space
