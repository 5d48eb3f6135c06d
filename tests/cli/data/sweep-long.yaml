# tests/cli: cases long enough to be stopped by a signal (about 12 s each).
base: ../../../data/configs/scole-orbit.yaml
parameters:
  - {key: simulation.duration, values: [3000, 3001, 3002]}
report: [simulation.end_time]
