# expect: key 'modes.count': the number is too long
# Mistake: a number of 120 digits (numbers have at most 100 characters; a 27 000-digit one crashed the reader).
model: ../../models/scole.yaml
environment:
  type: space
modes:
  count: 111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111
