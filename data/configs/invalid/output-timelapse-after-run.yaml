# expect: key 'output.timelapse.times[2]': an instant after the end of the run (got '4'; allowed: times from 0 to simulation.duration = 3 s)
# Mistake: a time-lapse instant after simulation.duration: an input error before the run (it
# failed after the integration, losing the run, before issue 14).
model: ../../models/scole.yaml
environment:
  type: space
maneuver:
  type: bang_bang
  axis: x
  angle_deg: 30
  max_moment: 20
  about: B
simulation:
  equations: quasi_modal
  modes: 20
  duration: 3.0
output:
  timelapse:
    times: [0.0, 1.0, 4.0]
