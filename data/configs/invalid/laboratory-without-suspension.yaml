# expect: the laboratory environment needs a model with a 'suspension' section
# Mistake: the laboratory environment with a model that has no suspension.
model: ../../models/invalid/no-suspension.yaml
environment:
  type: laboratory
