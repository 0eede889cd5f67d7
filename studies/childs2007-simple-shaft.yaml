# Childs & Bhattacharya (2007), "Simple Shaft Model Analysis" and Table 1
# (analytic columns), Figs. 4 and 5 (scripts/plot friction-curve): a 12.04 m drill-pipe-like steel shaft,
# pinned-pinned, rubbing a stiff housing at mid-span or quarter-span, with the
# one-mode (Black's Jeffcott) and seven-mode extended-Black models.
# Expected whip frequencies: n=1: 8.29 Hz (b=L/2), 6.26 Hz (b=L/4);
#                            n=7: 7.765 Hz (b=L/2), 4.76 Hz (b=L/4).
study: childs2007-simple-shaft
description: Simple shaft, Table 1 analytic columns (mid- and quarter-span, n = 1 and 7)
model:
  rotor:
    type: uniform_beam
    length: 12.04            # m
    diameter: 0.1778         # m, solid steel shaft
    density: 7833            # kg/m^3
    youngs_modulus: 2.068e11 # Pa
    modes: 7
    damping_ratio: 0.005     # = c_r / (2 sqrt(k_r m_r)) of the Jeffcott equivalent (c_r = 182 N s/m)
    contact_location: 6.02   # m, mid-span
    radius: 0.0889           # m, rotor radius at the rub
  stator:
    mass: 139                # kg
    stiffness: 3.361e6       # N/m (housing natural frequency ~24.75 Hz)
    damping: 216             # N s/m
  contact:
    clearance: 0.04445       # m, 0.13335 - 0.0889
    friction: 0.25
analyses:
  analytic:
    max_frequency_hz: 50
    curve_points: 2000       # store mu*(Omega) for the friction-curve plots (Figs. 4 and 5)
sweep:
  grid:
    model.rotor.contact_location: [6.02, 3.01]   # L/2 and L/4
    model.rotor.modes: [1, 7]
