# The 30-degree SCOLE roll (Sec. VIII) for three moment limits and the three actuation schemes
# of Figs. 5-6 (nine cases), and one deliberately broken case (a negative moment limit:
# recorded as input_error, the sweep goes on).
#   scole-sim sweep data/sweeps/roll30-mmax-actuation.yaml -j 2 -o out/roll30-sweep
# Schema: docs/config.md, "Sweeps"; the table DIR/sweep.csv: docs/results.md. Each case has one
# scheme, so of the three energy columns one is filled per row.
base: ../configs/scole-roll30.yaml
parameters:
  - key: maneuver.max_moment
    values: [10, 20, 40]            # lb ft
  - key: actuation.schemes
    values:
      - [{name: shuttle, type: reference_body}]
      - [{name: ten_actuators, type: discrete, body_actuators: true,
          actuators: [{point: T, force: y}, {point: T, force: z}, {point: H, force: y}, {point: H, force: z}]}]
      - [{name: distributed, type: distributed}]
cases:
  - {maneuver.max_moment: -10}      # broken on purpose: must be positive
report: [maneuver.final_time, maneuver.peak_rate, energy.final.shuttle, energy.final.ten_actuators,
         energy.final.distributed, validity.small_motion]
