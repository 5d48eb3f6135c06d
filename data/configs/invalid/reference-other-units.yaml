# expect: the reference values are in other units than the model (got 'ft-slug-s'
# Mistake: an SI model compared with the paper's ft-slug-s values.
model: ../../models/invalid/no-suspension.yaml
environment:
  type: space
reference: ../../reference/scole-paper.yaml
