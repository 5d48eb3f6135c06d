# expect: expected a map (got 'a list'
# Mistake: the scenario written as a list.
- model: ../../models/scole.yaml
- environment: {type: space}
