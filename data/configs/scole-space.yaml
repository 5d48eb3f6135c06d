# The SCOLE spacecraft free-flying in space (no gravity, no cable): mass properties and the
# free-free modes, beside the paper's Table 4 column 2.
#   scole-sim data/configs/scole-space.yaml -o out/scole-space
model: ../models/scole.yaml
environment:
  type: space
modes:
  count: 20
reference: ../reference/scole-paper.yaml
