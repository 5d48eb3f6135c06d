# expect: urdf-malformed.urdf:15:1: malformed XML: Error reading end tag
# Mistake: in the model file: its URDF is not well-formed XML (a link never closed).
model: ../../models/invalid/urdf-malformed.yaml
environment:
  type: space
