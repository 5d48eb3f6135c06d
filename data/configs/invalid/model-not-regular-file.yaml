# expect: /dev/zero: not a regular file
# Mistake: the model is a device (/dev/zero never ends; a FIFO would block): only regular files are read.
model: /dev/zero
environment:
  type: space
