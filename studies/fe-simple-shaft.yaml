# Table 1 of Childs & Bhattacharya (2007) through the finite-element path: the
# simple shaft (12.04 m, d = 0.1778 m, pinned) as an Euler-Bernoulli FE rotor
# of 40 elements on 1e12 N/m bearings, rubbing the 139 kg housing. The whip
# frequencies must match the uniform-beam closed form (8.2989, 7.7766, 6.2580,
# 4.7612 Hz for the four rows) within 0.1 %.
study: fe-simple-shaft
description: Table 1 (simple shaft) with the rotor as a finite-element model
model:
  rotor:
    type: finite_element
    beam: euler_bernoulli
    material:
      density: 7833
      youngs_modulus: 2.068e11
      poisson_ratio: 0.3          # unused by Euler-Bernoulli elements (no shear)
    sections:
      - {length: 12.04, diameter: 0.1778, elements: 40}
    bearings:                     # pinned ends: stiff enough that omega_1 moves by ~1e-7
      - {location: 0, stiffness: 1.0e12}
      - {location: 12.04, stiffness: 1.0e12}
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
  zip:
    model.rotor.contact_location: [6.02, 6.02, 3.01, 3.01]
    model.rotor.modes: [1, 7, 1, 7]
