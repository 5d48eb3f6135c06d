# expect: cannot load the model
# Mistake: 'model' names a directory, not a file.
model: ../../models
environment:
  type: space
