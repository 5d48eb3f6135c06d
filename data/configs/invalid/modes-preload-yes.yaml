# expect: key 'modes.preload': expected a boolean (got 'yes'
# Mistake: 'yes' for a boolean (only true/false).
model: ../../models/scole.yaml
environment:
  type: laboratory
modes:
  preload: yes
