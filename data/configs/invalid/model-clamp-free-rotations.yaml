# expect: key 'suspension.support.free_rotations': only a universal joint has free rotations
# Mistake: in the model file: free_rotations on a clamp.
model: ../../models/invalid/clamp-free-rotations.yaml
environment:
  type: laboratory
