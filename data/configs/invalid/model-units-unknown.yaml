# expect: key 'units': unknown unit system (got 'imperial'
# Mistake: in the model file: units: 'imperial' is no unit system (ft-slug-s or SI).
model: ../../models/invalid/units-unknown.yaml
environment:
  type: space
