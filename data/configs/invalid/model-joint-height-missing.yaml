# expect: key 'suspension.joint_height': missing required key
# Mistake: in the model file: placement 'level' without joint_height.
model: ../../models/invalid/joint-height-missing.yaml
environment:
  type: laboratory
