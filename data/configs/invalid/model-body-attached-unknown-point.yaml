# expect: key 'bodies[0].attached[0]': unknown point (got 'Z'
# Mistake: in the model file: the body is attached at 'Z', which is not under 'points'.
model: ../../models/invalid/body-attached-unknown-point.yaml
environment:
  type: space
