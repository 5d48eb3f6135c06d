# The SCOLE spacecraft free-flying in space (no gravity, no cable): mass properties and the
# free-free modes, beside the paper's Table 4 column 2.
#   scole-sim data/configs/scole-space.yaml -o out/scole-space
model: ../models/scole.yaml
environment:
  type: space
modes:
  count: 20
reference: ../reference/scole-paper.yaml
# The ten flexible modes of Table 4 column 2 as pictures: mode-7.png ... mode-16.png (modes 1-6
# are the rigid-body ones, not drawn) and modes.png, all ten in rows of four.
output:
  modes: {count: 10, amplification: 0.15, view: x, up: -z}
