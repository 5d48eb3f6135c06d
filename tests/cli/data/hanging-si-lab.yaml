# The hanging minimal model in the laboratory, with every scenario key given (docs/config.md).
model: hanging-si-model.yaml
environment:
  type: laboratory
  gravity: 9.81
modes:
  count: 12
  preload: true
  rigid_gravity: true
  rotation_coupling: true
