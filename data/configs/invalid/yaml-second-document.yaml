# expect: yaml-second-document.yaml:9:1: a second YAML document (after '---') in the file
# Mistake: a second YAML document after '---' (it was ignored silently: modes.count 6 had no effect).
model: ../../models/scole.yaml
environment:
  type: space
modes:
  count: 4
---
modes:
  count: 6
