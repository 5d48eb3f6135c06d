# expect: duplicate key
# Mistake: 'modes' given twice; yaml-cpp would keep the first silently.
model: ../../models/scole.yaml
environment:
  type: space
modes:
  count: 5
modes:
  count: 6
