# A run-down through the whirl band of the paper's 7-mode simple shaft at
# mid-span (Childs & Bhattacharya 2007, discussion of Figs. 7 and 11): the
# rotor whips at ~7.77 Hz from 360 rpm down to the whip onset (~233 rpm), the
# precession then drops through the whirl-whip transition and follows rolling,
# Omega = omega r / (C_r + delta), until contact is lost at the lower band edge
# (~76 rpm). Look at it with:
#   scripts/plot cascade childs2007-simple-shaft-rundown.db --case 1
#   studyrun query childs2007-simple-shaft-rundown.db "SELECT * FROM precession_track"
study: childs2007-simple-shaft-rundown
description: Run-down 360 -> 40 rpm through whip, the transition and whirl (7 modes, mid-span)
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
    stiffness: 1.0e9
analyses:
  analytic:
    max_frequency_hz: 50
    curve_points: 1000
  transient:
    speed_profile: {from_rpm: 360, to_rpm: 40}   # linear in time over the run
    duration_s: 120
    store_series: 60000      # for the cascade and orbit plots
    track_windows: 120       # time-resolved precession: one window per second
    initial:
      eccentricity: 1.0005
      precession_hz: -5
