# tests/cli: a grid axis, a seeded uniform axis (3 draws per grid point) and an explicit case.
base: ../../../data/configs/scole-roll30.yaml
parameters:
  - {key: maneuver.max_moment, values: [20, 40]}
  - {key: maneuver.actuator_rate, uniform: [5, 20]}
samples: 3
seed: 7
cases:
  - {maneuver.max_moment: 30, simulation.solver.method: bdf}
report: [energy.final, maneuver.final_time, simulation.equations]
