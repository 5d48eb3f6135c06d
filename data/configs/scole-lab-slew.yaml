# A 20-degree yaw slew of the laboratory SCOLE about its joint B (minimum-time bang-bang,
# 20 lb-ft, actuator lag 10 1/s), the nonlinear laboratory equations (Eq. 32) in reduced
# coordinates; the moment is the one that makes the rigid slew exact for the hanging article
# (Eq. 47). Along the slew, the equations linearised about the rigid reference (Eq. 52 form)
# are exported at t = 1 s (Matrix Market, for controller design) and their frozen eigenvalues
# reported at four instants: the rocking pair gains and loses real parts of about 0.3 1/s.
#   scole-sim data/configs/scole-lab-slew.yaml -o out/scole-lab-slew
model: ../models/scole.yaml
environment:
  type: laboratory
maneuver:
  type: bang_bang
  axis: z
  angle_deg: 20
  max_moment: 20            # lb ft
  actuator_rate: 10         # 1/s
  about: B
simulation:
  equations: nonlinear
  modes: 12                 # clamped appendage modes (+ the sag shape)
  cable_modes: 8
  duration: 5.0             # s: the slew (2.61 s) and the vibration after it
  output_step: 0.02
  solver: {method: bdf, rtol: 1.0e-8, atol: 1.0e-10}
  eigenvalues_at: [0.0, 1.0, 2.0, 3.0]
  eigen_count: 10
  export_matrices_at: [1.0]
