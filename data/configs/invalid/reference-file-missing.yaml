# expect: key 'reference'
# Mistake: the reference file does not exist (the error should say where it was named).
model: ../../models/scole.yaml
environment:
  type: space
reference: ../../reference/no-such-reference.yaml
