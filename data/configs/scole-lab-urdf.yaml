# The SCOLE laboratory article as scole-lab.yaml, with the rigid parts (plate, stacks, CMG,
# attachment points) read from data/models/scole.urdf: the same results to round-off.
#   scole-sim data/configs/scole-lab-urdf.yaml -o out/scole-lab-urdf
model: ../models/scole-urdf.yaml
environment:
  type: laboratory
  gravity: standard
modes:
  count: 24
reference: ../reference/scole-paper.yaml
