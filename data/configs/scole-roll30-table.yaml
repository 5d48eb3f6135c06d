# A prescribed roll from a table of (time, angle): 30 degrees about x0 through the centre of
# mass in 4 s, clamped cubic spline between the rows (rate zero at both ends), quasi-modal
# first-order equations with consistent stiffening.
#   scole-sim data/configs/scole-roll30-table.yaml -o out/roll30-table
model: ../models/scole.yaml
environment:
  type: space
maneuver:
  type: table
  axis: x
  about: center_of_mass
  table:            # [time s, angle deg]
    - [0.0, 0.0]
    - [1.0, 3.0]
    - [2.0, 15.0]
    - [3.0, 27.0]
    - [4.0, 30.0]
  after: rest       # braked to rest at the last row (4 s) and held to the end of the run (6 s)
simulation:
  equations: quasi_modal
  modes: 20
  stiffening: consistent
  duration: 6.0
  solver: {method: adams, rtol: 1.0e-8, atol: 1.0e-10}
