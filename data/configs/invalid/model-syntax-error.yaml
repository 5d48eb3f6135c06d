# expect: invalid/syntax-error.yaml:
# Mistake: in the model file: a YAML syntax error (unclosed flow map).
model: ../../models/invalid/syntax-error.yaml
environment:
  type: space
