# expect: key 'modes.count': expected a number (got 'twenty'
# Mistake: a word for a number.
model: ../../models/scole.yaml
environment:
  type: space
modes:
  count: twenty
