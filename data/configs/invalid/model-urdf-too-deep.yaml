# expect: urdf-too-deep.urdf:5: XML elements nested too deeply
# Mistake: in the model file: its URDF nests elements more than 100 deep (the XML parser recurses per level).
model: ../../models/invalid/urdf-too-deep.yaml
environment:
  type: space
