# Childs & Bhattacharya (2007), Table 1, "Numerical Simulation" column for the
# simple rotor: nonlinear transient simulations of the 7-mode simple shaft with
# a slip-dependent Coulomb force and a very stiff contact (k_L = 1e9 N/m), at
# mid-span and quarter-span contact, over a speed sweep across the first whirl
# band and into whip.
# Expected: backward whirl at the rolling rate Omega = omega r / (C_r + delta)
# inside the band (75.8-233 rpm mid-span, 75.8-143 rpm quarter-span), whip
# above it at the analytic whip frequency (Table 1: 7.765 Hz and 4.76 Hz), no
# contact below the band. The whip builds up over ~30 s, hence 40 s runs
# judged over their last 10 s.
#   studyrun run studies/childs2007-simple-shaft-transient.yaml
#   studyrun query childs2007-simple-shaft-transient.db "SELECT rotor_contact_location, speed_rpm,
#       round(precession_hz, 3), regime, predicted_regime FROM whirl_whip_map ORDER BY 1 DESC, 2"
study: childs2007-simple-shaft-transient
description: Simple shaft, Table 1 numerical column and a whirl-to-whip speed sweep (7 modes, mid- and quarter-span)
model:
  rotor:
    type: uniform_beam
    length: 12.04
    diameter: 0.1778
    density: 7833
    youngs_modulus: 2.068e11
    modes: 7
    damping_ratio: 0.005
    contact_location: 6.02
    radius: 0.0889
  stator:
    mass: 139
    stiffness: 3.361e6
    damping: 216
  contact:
    clearance: 0.04445
    friction: 0.25
    law: linear
    stiffness: 1.0e9          # N/m, "very large k_L"
    damping: 0
    friction_direction: slip
analyses:
  analytic:
    max_frequency_hz: 50
  transient:
    speeds_rpm: [50, 100, 120, 140, 160, 200, 220, 260, 300, 360]
    duration_s: 10
    settle_fraction: 0.75
    store_series: 8000        # for the orbit plots
    initial:
      eccentricity: 1.0005    # just touching, through the first mode
      precession_hz: -5       # a backward kick (where the analytic model predicts no orbit)
      from: analytic          # on the analytic whirl or whip orbit where there is one
sweep:
  grid:
    model.rotor.contact_location: [6.02, 3.01]
