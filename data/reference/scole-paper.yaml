# Values printed in Meirovitch & Quinn 1987 (J. Guidance 10(5)), Sec. VIII: Table 3, I_B and
# Table 4. Regression targets; the tests state the tolerance of each comparison and why.
source: "Meirovitch & Quinn 1987, Sec. VIII, Tables 3-4 and the matrix I_B"
units: ft-slug-s
total_mass: 23.884                                  # text of Sec. VIII
center_of_mass: [-0.1539, 0.0116, 0.4822]           # Table 3, R.B. mass center (undeformed)
sagged_center_of_mass: [-0.1546, 0.0104, 0.4817]    # Table 3, "true mass center"
inertia_about_joint:                                # I_B, about the universal joint
  - [65.9409, -0.006082, 7.4305]
  - [-0.006082, 89.0227, 2.1118]
  - [7.4305, 2.1118, 87.5150]
frequencies_hz:
  # Table 4 column 1, rows 1-20 in order (equilibrium position, laboratory).
  laboratory: [0.0, 0.0266, 0.0334, 0.2753, 0.2753, 1.0214, 1.0927, 2.8699, 4.1410, 7.2120,
               11.8889, 11.9976, 11.9980, 14.5271, 17.8807, 23.9952, 23.9952, 29.4619, 31.9790,
               35.6083]
  # Table 4 column 2 (zero gravity, space): rows 1-5 and 15 are the six rigid-body modes,
  # rows 12, 13, 16, 17 (cable modes) are blank; listed here sorted.
  space: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.9563, 1.0221, 2.8580, 4.1224, 7.1357, 11.8067,
          14.4703, 29.3766, 31.8650, 35.5681]
