# expect: key 'members[1].to': unknown point (got 'tip'
# Mistake: in the model file: a member ends at 'tip', which is not under 'points'.
model: ../../models/invalid/member-unknown-point.yaml
environment:
  type: space
