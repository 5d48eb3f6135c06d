# Free-floating SCOLE, no forces: spinning about a non-principal axis with the appendage
# deflected in its first clamped mode, the nonlinear equations (Eq. 18). Energy and angular
# momentum must be conserved: summary.json reports their largest relative drift.
#   scole-sim data/configs/free-tumble.yaml -o out/free-tumble
model: ../models/scole.yaml
environment:
  type: space
simulation:
  equations: nonlinear
  modes: 12                 # clamped appendage modes as admissible functions (0: every FE DOF)
  duration: 20.0            # s: ~20 periods of the first flexible mode, ~2 tumbles
  output_step: 0.05
  solver: {method: adams, rtol: 1.0e-11, atol: 1.0e-13}
  initial:
    angular_velocity: [0.3, 0.2, 0.5]   # rad/s, body frame
    mode_amplitude: 0.15                 # of the first clamped mode (mass-normalised): 0.42 ft
