# The Yu et al. (2002) rig as Childs & Bhattacharya (2007) describe it (their
# Fig. 6): Table 1's row "Yu et al. case" (analytic 40 Hz for one mode at
# b = 0.366 m, 42 Hz for one mode at b = L/2, 38 Hz for seven modes; 38 Hz
# simulated) and their Fig. 8 (mu*(Omega) of the three models).
#
# Stated by the paper: a uniform solid shaft d = 0.01 m, L = 0.56 m; two
# 0.8 kg disks at midspan; contact at b = 0.366 m; r/C_r = 13.3; porous metal
# bearings; whip began near 1500 rpm at the rotor's critical speed.
# Everything else is an assumption, each with its reason beside it.
#
# ONE CALIBRATED VALUE: the stator stiffness k_s = 1.2e5 N/m, chosen so that
# the one-mode model at b = 0.366 m whips at 40 Hz (Table 1); the paper does
# not give the stator. Every other figure (n = 1 at L/2, n = 7, the transient
# whip, the onset speeds) is a prediction.
study: yu2002-rig
description: Yu et al.'s rig (Childs & Bhattacharya 2007, Table 1 and Fig. 8)
model:
  rotor:
    type: finite_element
    beam: timoshenko
    material:
      density: 7850             # assumed: steel (not stated)
      youngs_modulus: 2.0e11    # assumed: steel
      poisson_ratio: 0.3        # assumed: steel
    sections:                   # one uniform shaft; nodes at the disks (0.28 m) and the contact (0.366 m)
      - {length: 0.28, diameter: 0.01, elements: 14}
      - {length: 0.086, diameter: 0.01, elements: 4}
      - {length: 0.194, diameter: 0.01, elements: 10}
    disks:                      # stated: two 0.8 kg disks at midspan; inertias not stated, left out
      - {location: 0.28, mass: 0.8}
      - {location: 0.28, mass: 0.8}
    bearings:                   # assumed: porous bushings as stiff supports (1e8 N/m, ~4000 x the shaft's
      - {location: 0, stiffness: 1.0e8}     # midspan stiffness): the paper's pinned-pinned beam. First
      - {location: 0.56, stiffness: 1.0e8}  # critical 19.6 Hz (1176 rpm), below the ~1500 rpm Yu et al. saw
    modes: 7
    damping_ratio: 0.01         # assumed: a lightly damped steel shaft in bushings
    contact_location: 0.366
    radius: 0.005               # stated via the shaft: d / 2
  stator:
    type: point_mass            # Black's stator, as the paper extends it
    mass: 0                     # assumed: a rub block stiffly mounted, its mass not stated (Eq. 13)
    stiffness: 1.2e5            # CALIBRATED: one-mode whip at b = 0.366 m = 40 Hz (Table 1)
    damping: 5                  # assumed: light (the transient's massless stator needs c_s > 0)
  contact:
    clearance: 3.76e-4          # stated: r / C_r = 13.3
    friction: 0.3               # assumed: dry steel on brass; whip frequencies barely depend on it
    stiffness: 1.0e9            # assumed: a stiff contact (the paper's "very large k_L")
analyses:
  analytic:
    max_frequency_hz: 120
    curve_points: 600           # mu*(Omega) for Fig. 8 (scripts/plot friction-curve)
  transient:
    speeds_rpm: [1500, 2400]    # constant speed above the onset: whip (Yu et al. saw it from ~1500 rpm)
    duration_s: 2
    settle_fraction: 0.5
    initial:
      from: analytic            # start on the analytic whip orbit
sweep:
  zip:                          # Table 1's three models: n = 1 and 7 at b = 0.366 m, n = 1 at b = L/2
    model.rotor.contact_location: [0.366, 0.28, 0.366]
    model.rotor.modes: [1, 1, 7]
