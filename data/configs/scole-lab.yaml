# The SCOLE laboratory article hanging from its cable: mass properties, static equilibrium
# under gravity and natural frequencies, beside the paper's Table 3, I_B and Table 4 column 1.
#   scole-sim data/configs/scole-lab.yaml -o out/scole-lab
model: ../models/scole.yaml
environment:
  type: laboratory
  gravity: standard          # or a number in the model's units (ft/s^2)
modes:
  count: 24
reference: ../reference/scole-paper.yaml
