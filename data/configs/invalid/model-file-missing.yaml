# expect: key 'model': cannot load the model
# Mistake: the model file does not exist.
model: ../../models/no-such-model.yaml
environment:
  type: space
