# The 30-degree SCOLE roll for three moment limits, and one deliberately broken case (a
# negative moment limit: recorded as input_error, the sweep goes on).
#   scole-sim sweep data/sweeps/roll30-mmax-actuation.yaml -j 2 -o out/roll30-sweep
# Schema: docs/config.md, "Sweeps"; the table DIR/sweep.csv: docs/results.md.
base: ../configs/scole-roll30.yaml
parameters:
  - key: maneuver.max_moment
    values: [10, 20, 40]            # lb ft
  # The actuation-scheme axis goes here once scenarios have the `actuation` keys (issue 4),
  # e.g. (three schemes x three limits = nine cases):
  #   - key: actuation.scheme
  #     values: [shuttle, distributed, ten_actuators]
cases:
  - {maneuver.max_moment: -10}      # broken on purpose: must be positive
report: [maneuver.final_time, maneuver.peak_rate, energy.final, energy.peak, validity.small_motion]
