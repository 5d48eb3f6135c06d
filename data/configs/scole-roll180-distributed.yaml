# Fig. 8 of the paper: the 180-degree roll (M_max = 60 lb-ft, lambda = 10 1/s, about x0 through B)
# produced by distributed forces (Eq. 60 from the rotation point B), beside the same roll from the
# shuttle alone and from the tangential law (m(p) (a_O + w' x r), its centrifugal part left to the
# shuttle). The shuttle-only roll leaves the small-motion range (the run warns); with Eq. 60 only
# the radial part m th'^2 r_B of the centrifugal loads (no moment about B) deforms the appendage:
# timelapse-distributed.png is Fig. 8a, plot-modal-forces.png Fig. 8b. docs/theory.md Sec. 11.
#   scole-sim data/configs/scole-roll180-distributed.yaml -o out/roll180-distributed
model: ../models/scole.yaml
environment:
  type: space
maneuver:
  type: bang_bang
  axis: x
  angle_deg: 180
  max_moment: 60            # lb ft
  actuator_rate: 10         # 1/s
  about: B
actuation:
  schemes:
    - {name: shuttle, type: reference_body}
    - {name: distributed, type: distributed}
    - {name: distributed_tangential, type: distributed_tangential}
simulation:
  equations: quasi_modal
  modes: 20
  stiffening: conventional  # the paper's equations (Eq. 18c); consistent (the default) gives 0.88 ft, 0.117 rad and 0.17 ft, 0.033 rad
  duration: 6.0
  solver: {method: adams, rtol: 1.0e-8, atol: 1.0e-10}
output:
  plots: true
  timelapse:
    times: [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0]   # s
    amplification: 10       # FACT
    view: x
    up: z
    width: 320
    height: 480
