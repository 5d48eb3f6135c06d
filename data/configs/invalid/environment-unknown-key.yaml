# expect: key 'environment.gravity_g': unknown key
# Mistake: 'gravity_g' instead of 'gravity'.
model: ../../models/scole.yaml
environment:
  type: laboratory
  gravity_g: 32.174
