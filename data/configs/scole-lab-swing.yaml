# The laboratory SCOLE hanging from its cable (Sec. III), set swinging and rocking: the plate
# given an angular velocity about x0 and z0, the appendage deflected in its first clamped mode;
# the nonlinear laboratory equations (Eq. 32) in reduced coordinates. No forces act but gravity,
# so the energy of the motion about the hanging state is conserved (summary.json reports its
# largest relative drift as conservation.energy_rel_drift).
#   scole-sim data/configs/scole-lab-swing.yaml -o out/scole-lab-swing
model: ../models/scole.yaml
environment:
  type: laboratory
simulation:
  equations: nonlinear
  modes: 12                 # clamped appendage modes (+ the static sag shape); 0: every FE DOF
  cable_modes: 8            # Craig-Bampton cable modes (+ B's three static shapes + sag)
  duration: 8.0             # s: two pendulum periods (0.27 Hz), ~8 periods of the mast bending
  output_step: 0.02
  solver: {method: bdf, rtol: 1.0e-9, atol: 1.0e-11}
  initial:
    angular_velocity: [0.02, 0.0, 0.05]   # rad/s, body frame
    mode_amplitude: 0.2                    # of the first clamped mode (mass-normalised)
