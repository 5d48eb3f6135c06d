# expect: key 'output.timelapse.width': image size out of range (got '0'; allowed: an integer from 16 to 4096 px)
# Mistake: a picture zero pixels wide.
model: ../../models/scole.yaml
environment:
  type: space
output:
  timelapse:
    times: [0, 1.5, 3]
    width: 0
