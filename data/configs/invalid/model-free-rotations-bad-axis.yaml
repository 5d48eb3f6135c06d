# expect: key 'suspension.joint.free_rotations': unknown rotation axis (got 'w'
# Mistake: in the model file: free_rotations names an axis 'w'.
model: ../../models/invalid/free-rotations-bad-axis.yaml
environment:
  type: laboratory
