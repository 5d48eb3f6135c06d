# expect: key 'model': missing required key
# Mistake: no model.
environment:
  type: space
modes:
  count: 10
