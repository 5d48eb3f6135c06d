# expect: gravity is only used in the laboratory environment
# Mistake: gravity given for the space environment.
model: ../../models/scole.yaml
environment:
  type: space
  gravity: standard
