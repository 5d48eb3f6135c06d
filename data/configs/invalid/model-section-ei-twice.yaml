# expect: key 'sections.tube.EI': give either EI or EI_y and EI_z, not both
# Mistake: in the model file: EI and EI_y given together.
model: ../../models/invalid/section-ei-twice.yaml
environment:
  type: space
