# A generic flexible spacecraft that is not SCOLE: a 500-kg rigid hub with two 6-m aluminium
# tube booms along +y0 and -y0, each with a 5-kg instrument at its tip. SI units.
#   [C] chosen here, as a typical small-satellite boom: tube 50 mm outer diameter, 2 mm wall,
#       E = 70 GPa, G = 26 GPa, rho = 2700 kg/m^3:
#       A = 3.016e-4 m^2 -> EA = 2.11e7 N, mass/length = 0.814 kg/m;
#       I = 8.70e-8 m^4 -> EI = 6.09e3 N m^2; J = 2 I -> GJ = 4.52e3 N m^2;
#       polar radius of gyration^2 = J / A = 5.77e-4 m^2.
#   The hub: a 1.2-m cube, I = m a^2 / 6 = 120 kg m^2 about each axis.
#   First cantilever frequency of a boom with its tip mass: about 0.6 Hz (k = 3 EI / L^3 on
#   5 kg + 0.24 of the boom's 4.9 kg); the free-free antisymmetric mode is higher (the hub turns).
# Used by data/configs/hub-slew45.yaml and data/sweeps/hub-boom-ei-tip-mass.yaml.
name: hub with two booms
units: SI
points:
  O:       [0, 0, 0]          # hub centre of mass, frame origin
  root_a:  [0, 0.6, 0]        # boom roots on the hub faces
  root_b:  [0, -0.6, 0]
  tip_a:   [0, 6.6, 0]        # boom tips: 6 m out
  tip_b:   [0, -6.6, 0]
sections:
  boom: {EA: 2.11e7, EI: 6.09e3, GJ: 4.52e3, mass_per_length: 0.814, Ixx_per_m: 5.77e-4}
bodies:
  - name: hub
    mass: 500
    center_of_mass: [0, 0, 0]
    inertia: {xx: 120, yy: 120, zz: 120}
    attached: [root_a, root_b]
members:
  - {name: boom_a, group: booms, from: root_a, to: tip_a, section: boom, elements: 12}
  - {name: boom_b, group: booms, from: root_b, to: tip_b, section: boom, elements: 12}
lumped_masses:
  - {name: instrument_a, point: tip_a, mass: 5}
  - {name: instrument_b, point: tip_b, mass: 5}
