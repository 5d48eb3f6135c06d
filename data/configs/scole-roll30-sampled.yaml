# The 30-degree roll of Fig. 4a with discrete-time switching: a controller that reads the state
# and changes the command only every 0.1 s (the paper does not give its period). Each switch
# comes late, so the roll ends past 30 degrees and the moment overshoots zero at the last switch
# (summary.json maneuver.final_error, maneuver.final_rate). Shuttle-only actuation, quasi-modal.
#   scole-sim data/configs/scole-roll30-sampled.yaml -o out/roll30-sampled
model: ../models/scole.yaml
environment:
  type: space
maneuver:
  type: bang_bang
  axis: x
  angle_deg: 30
  max_moment: 20            # lb ft
  actuator_rate: 10         # 1/s
  sample_period: 0.1        # s
  about: B
simulation:
  equations: quasi_modal
  modes: 20
  duration: 6.0
  solver: {method: adams, rtol: 1.0e-8, atol: 1.0e-10}
