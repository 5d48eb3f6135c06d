# expect: urdf-joint-not-fixed.urdf:10: joint 'hub_to_A': only fixed joints are allowed (got 'continuous'
# Mistake: in the model file: the URDF attaches A by a continuous joint.
model: ../../models/invalid/urdf-joint-not-fixed.yaml
environment:
  type: space
