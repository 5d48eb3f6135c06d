# expect: key 'members[1].section': unknown section (got 'pipe'
# Mistake: in the model file: a member names section 'pipe', which is not under 'sections'.
model: ../../models/invalid/member-unknown-section.yaml
environment:
  type: space
