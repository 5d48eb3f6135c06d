# A rest-to-rest translation (Eq. 61) of SCOLE in free space: 2 ft along y0 in minimum time with
# at most 5 lb through the actuator dF/dt = 10 (F_cmd - F), first-order equations (quasi-modal,
# 20 pre-maneuver modes). Pushing the shuttle only shakes the appendage; the force density
# m(p) a_0(t) of Eq. 61 moves every particle with the frame and excites no flexible mode at all (no rotation, so no
# centrifugal force): its vibration energy stays at round-off.
#   scole-sim data/configs/scole-translate.yaml -o out/translate
model: ../models/scole.yaml
environment:
  type: space
maneuver:
  type: bang_bang
  motion: translation
  axis: y
  distance: 2.0             # ft
  max_force: 5.0            # lb
  actuator_rate: 10         # 1/s
actuation:
  schemes:
    - {name: shuttle, type: reference_body}
    - {name: distributed, type: distributed}
simulation:
  equations: quasi_modal     # first_order: full FE order (slower: use bdf, rtol 1e-6; max_order auto is 2)
  modes: 20
  duration: 8.0             # s
  output_step: 0.02
  solver: {method: adams, rtol: 1.0e-8, atol: 1.0e-12}
