# expect: key 'suspension.members': the suspension is one cable member
# Mistake: in the model file: the suspension names two members.
model: ../../models/invalid/suspension-two-members.yaml
environment:
  type: laboratory
