# expect: key 'output.timelaps': unknown key
# Mistake: 'timelaps' instead of 'timelapse' in the pictures' section.
model: ../../models/scole.yaml
environment:
  type: space
output:
  plots: true
  timelaps:
    times: [0, 1, 2]
