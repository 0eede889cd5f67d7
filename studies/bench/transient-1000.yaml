# Performance study (issue 4): 1,000 transient runs of the 7-mode simple shaft,
# 50 speeds across the whirl band into whip x 20 contact stiffnesses, 2 s each.
# Run it with: scripts/bench-study studies/bench/transient-1000.yaml 3
study: bench-transient-1000
description: 1000 transient runs for --jobs scaling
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
  transient:
    speeds_rpm: {linspace: [60, 400, 50]}
    duration_s: 2
    initial:
      eccentricity: 1.0005
      precession_hz: -5
sweep:
  grid:
    model.contact.stiffness: {logspace: [1.0e7, 1.0e10, 20]}
