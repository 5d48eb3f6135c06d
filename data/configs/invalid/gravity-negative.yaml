# expect: key 'environment.gravity': must be positive (got '-32.174'
# Mistake: a negative gravity.
model: ../../models/scole.yaml
environment:
  type: laboratory
  gravity: -32.174
