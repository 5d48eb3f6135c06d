# expect: key 'suspension.joint.body': unknown body (got 'plate'
# Mistake: in the model file: the suspension joint is on body 'plate'; the body is 'hub'.
model: ../../models/invalid/joint-unknown-body.yaml
environment:
  type: laboratory
