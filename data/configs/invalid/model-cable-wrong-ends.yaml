# expect: the cable must run from the support point to the joint point (got 'ceiling -> A'
# Mistake: in the model file: the cable runs from the ceiling to A (the boom root), not to the joint B.
model: ../../models/invalid/cable-wrong-ends.yaml
environment:
  type: laboratory
