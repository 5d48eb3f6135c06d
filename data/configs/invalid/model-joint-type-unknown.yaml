# expect: key 'suspension.joint.type': not an allowed value (got 'ball'; allowed: clamp, pin, universal)
# Mistake: in the model file: joint type 'ball' (clamp, pin or universal).
model: ../../models/invalid/joint-type-unknown.yaml
environment:
  type: laboratory
