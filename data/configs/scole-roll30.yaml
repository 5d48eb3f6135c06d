# A 30-degree roll of SCOLE in free space: the settings of scole-roll180.yaml (minimum-time
# bang-bang about the joint's x0 axis, actuator dM/dt = 10 (M_cmd - M), moments on the shuttle
# only, quasi-modal equations) with a smaller angle and moment limit; the simulation runs to
# the maneuver's end + 2 s. The base of data/sweeps/roll30-mmax-actuation.yaml.
#   scole-sim data/configs/scole-roll30.yaml -o out/roll30
model: ../models/scole.yaml
environment:
  type: space
maneuver:
  type: bang_bang
  axis: x
  angle_deg: 30
  max_moment: 20            # lb ft
  actuator_rate: 10         # 1/s
  about: B
simulation:
  equations: quasi_modal
  modes: 20
  stiffening: conventional
  output_step: 0.01
  solver: {method: adams, rtol: 1.0e-8, atol: 1.0e-10}
