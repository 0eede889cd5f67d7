# Performance study (issue 3): 100,000 analytic cases of the paper's 7-mode
# simple shaft, grid over contact location x modes x damping ratio.
# Run it with scripts/bench-study.
study: bench-analytic-100k
description: 100k analytic cases for throughput and --jobs scaling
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
analyses:
  analytic:
    max_frequency_hz: 50
sweep:
  grid:
    model.rotor.contact_location: {linspace: [0.5, 11.5, 500]}
    model.rotor.modes: [7]
    model.rotor.damping_ratio: {logspace: [0.001, 0.05, 200]}
