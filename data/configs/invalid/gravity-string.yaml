# expect: key 'environment.gravity': expected a number (got 'earth'
# Mistake: a word other than 'standard' for gravity.
model: ../../models/scole.yaml
environment:
  type: laboratory
  gravity: earth
