# expect: key 'modes.shift': unknown key
# Mistake: a modes key that does not exist.
model: ../../models/scole.yaml
environment:
  type: space
modes:
  count: 10
  shift: 0.1
