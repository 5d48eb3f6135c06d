# expect: key 'material': unknown key
# Mistake: in the model file: a top-level key 'material' the format does not have.
model: ../../models/invalid/top-unknown-key.yaml
environment:
  type: space
