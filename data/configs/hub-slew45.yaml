# A 45-degree slew of the hub with two booms (data/models/hub-two-booms.yaml, SI) about z0,
# the axis normal to the booms' plane: minimum-time bang-bang with a 20 N m torque limit and a
# torque actuator of 5 1/s bandwidth, compared for two actuation schemes:
#   hub_torque:   the torque on the hub alone (the booms are shaken by their inertia);
#   distributed:  Eq. 60: each mass element pushed with its share of the rigid motion.
#   scole-sim data/configs/hub-slew45.yaml -o out/hub-slew45
# It reports the tip instrument's displacement and acceleration (sensors), its line-of-sight
# error (pointing), boom a's root and mid-span loads, and the residual vibration after the
# slew (summary.json residual.energy). The sweep data/sweeps/hub-boom-ei-tip-mass.yaml varies
# the booms' EI and a tip mass.
model: ../models/hub-two-booms.yaml
environment:
  type: space
maneuver:
  type: bang_bang
  axis: z
  angle_deg: 45
  max_moment: 20            # N m
  actuator_rate: 5          # 1/s
  about: O
actuation:
  schemes:
    - {name: hub_torque, type: reference_body}
    - {name: distributed, type: distributed}
simulation:
  equations: quasi_modal
  modes: 16                 # six rigid and ten flexible free-free modes
  duration: 25              # s: the maneuver (about 11 s) and 14 s of residual vibration
  output_step: 0.02
output:
  plots: true
  sensors:                  # the instrument at the tip of boom a, and boom a's mid-span
    - {name: tip_a, point: tip_a, measure: [displacement, acceleration], frame: [body, inertial]}
    - {name: mid_a, member: boom_a, at: 0.5, measure: [displacement]}
  pointing:                 # the instrument's line of sight, along x0 (normal to the boom)
    - {name: instrument, point: tip_a, direction: x}
  loads:                    # boom a where it leaves the hub, and at mid-span
    - {name: root_a, member: boom_a, at: 0}
    - {name: mid_a_load, member: boom_a, at: 0.5}
  timelapse:
    times: [0, 2, 4, 6, 8, 10, 12]
    amplification: 20
    view: z
    up: y
    width: 320
    height: 320
