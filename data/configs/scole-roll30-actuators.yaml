# The 30-degree roll of Sec. VIII (Figs. 5-7) in free space: minimum-time bang-bang with
# M_max = 20 lb-ft through the actuator dM/dt = 10 (M_cmd - M), about x0 through the joint B,
# the same maneuver produced by three actuation schemes (docs/theory.md, Sec. 11):
#   shuttle:       six actuators on the shuttle (the rigid body): tangential and centrifugal
#                  forces shake the appendage;
#   ten_actuators: those six plus four thrusters, two at the mast end (T) and two at the antenna
#                  hub (H), the commands fitted to Eq. 60's distributed force (resultant exact);
#   distributed:   Eq. 60 from the rotation point B: m(p) (w' x r_B + x m th'^2 along x0): cancels
#                  the tangential forces, and Eq. 60a the part of the centrifugal ones with a
#                  moment about B;
# The former law, m(p) (a_O + w' x r) with the centrifugal forces left to the shuttle, is
#   --set 'actuation.schemes[2].type=distributed_tangential'; the ten actuators fit it with
#   --set 'actuation.schemes[1].fits=distributed_tangential'.
# The paper's text puts the thrusters along x0 and y0; for a roll about x0 the tangential force
# has no x0 component (w' x r is normal to x0), so here they push along y0 and z0.
# It writes, besides summary.json and history.csv, the paper's time-lapse per scheme (Fig. 5:
# timelapse-<scheme>.png, the view along x0 from behind, deformations x 20), 3-D frames, the
# plots (Figs. 4, 6, 7, 8b) and a ParaView series per scheme (motion-<scheme>.pvd).
#   scole-sim data/configs/scole-roll30-actuators.yaml -o out/roll30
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
actuation:
  schemes:
    - {name: shuttle, type: reference_body}
    - name: ten_actuators
      type: discrete
      body_actuators: true             # forces along x0, y0, z0 at O and moments about them
      actuators:
        - {name: mast_end_y, point: T, force: y}
        - {name: mast_end_z, point: T, force: z}
        - {name: hub_y, point: H, force: y}
        - {name: hub_z, point: H, force: z}
    - {name: distributed, type: distributed}
simulation:
  equations: quasi_modal    # nonlinear | first_order | quasi_modal
  modes: 20                 # pre-maneuver modes, the six rigid ones included
  stiffening: conventional
  duration: 6.0             # s
  output_step: 0.01
  solver: {method: adams, rtol: 1.0e-8, atol: 1.0e-10}
output:
  plots: true
  paraview: true
  timelapse:
    times: [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0]   # s
    amplification: 20       # FACT
    view: x                 # along x0, from behind (the y0 z0 plane)
    up: z                   # z0 up: the antenna below the shuttle
    width: 320
    height: 480
  frames:
    times: [0.0, 1.4, 2.8]  # s: start, switch, end of the maneuver
    amplification: 20
    width: 1024
    height: 768
  # The antenna's centre (the hub H) and the boresight: the normal of the antenna plane at H,
  # z0 (docs/scole-geometry.md); history.csv 'hub ...', 'boresight error ...', summary.json
  # sensors.hub, pointing.boresight (docs/results.md, "Sensors", "Attitude and pointing").
  sensors:
    - {name: hub, point: H, measure: [displacement, acceleration]}   # body axes
  pointing:
    - {name: boresight, point: H, direction: z}
  loads:                    # member internal loads (docs/results.md, "Member internal loads")
    - {name: mast_root, member: mast_upper, at: 0}   # the mast where it leaves the shuttle (A)
