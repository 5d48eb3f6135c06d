# expect: key 'sections.tube.GJ': missing required key
# Mistake: in the model file: a section without its torsional stiffness GJ.
model: ../../models/invalid/section-gj-missing.yaml
environment:
  type: space
