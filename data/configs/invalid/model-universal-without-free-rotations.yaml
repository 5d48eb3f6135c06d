# expect: key 'suspension.joint.free_rotations': missing required key
# Mistake: in the model file: a universal joint that does not say which rotations are free.
model: ../../models/invalid/universal-without-free-rotations.yaml
environment:
  type: laboratory
