# expect: key 'solver': unknown key
# Mistake: a top-level key the scenario format does not have.
model: ../../models/scole.yaml
environment:
  type: space
solver: lanczos
