# expect: key 'modes': expected a map (got 'a list'
# Mistake: modes written as a list.
model: ../../models/scole.yaml
environment:
  type: space
modes: [count, 10]
