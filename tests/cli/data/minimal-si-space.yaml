# The minimal model free-flying in space (docs/config.md, docs/model-format.md).
model: minimal-si-model.yaml
environment:
  type: space
modes:
  count: 12
