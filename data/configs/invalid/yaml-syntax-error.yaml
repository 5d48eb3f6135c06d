# expect: YAML syntax error
# Mistake: an unclosed flow map.
model: ../../models/scole.yaml
environment: {type: space
modes:
  count: 10
