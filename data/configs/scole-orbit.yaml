# SCOLE in a circular low Earth orbit, the nonlinear equations with the Earth's point-mass
# gravity and its gravity-gradient terms (Eqs. 11, 18). Started aligned with the local
# vertical/local horizontal frame and turning with it, plus a small pitch and roll rate. With
# z0 toward the Earth this attitude is unstable in pitch: I_x < I_z (65.9 < 87.5 slug ft^2
# about B), and the frozen eigenvalues of the linearised equations (eigen-history.csv) show the
# divergence, a real root 0.85 n = 9.9e-4 1/s, beside Hill's relative-orbit frequencies n. Energy
# and angular momentum about the Earth's centre are conserved (conservation.* in summary.json).
#   scole-sim data/configs/scole-orbit.yaml -o out/scole-orbit
model: ../models/scole.yaml
environment:
  type: orbit
  altitude: 1.0e6           # ft (~305 km) above the equatorial radius, at perigee
  eccentricity: 0.0
  attitude: lvlh            # x0 along the velocity, z0 toward the Earth
simulation:
  equations: nonlinear
  modes: 8
  duration: 600.0           # s: a ninth of the 5480-s orbit
  output_step: 1.0
  solver: {method: adams, rtol: 1.0e-10, atol: 1.0e-6}
  initial:
    angular_velocity: [1.0e-4, 2.0e-4, 0.0]   # rad/s on top of the orbital rate
    mode_amplitude: 0.05
  eigenvalues_at: [0.0, 300.0]   # of the equations linearised along the rigid reference
  eigen_count: 12
