# A rotor with disks and bearings: a 10 mm steel shaft, 0.56 m long, with two
# 0.8 kg disks near midspan on soft, damped bearings (the layout of the Yu et
# al. rig the paper compares with; the bearing values here are illustrative,
# not that rig's). The modal analysis gives its Campbell diagram
# (scripts/plot campbell two-disk-rotor.db --case 1), the analytic analysis
# its whirl bands against a light stator, with the gyroscopic moments at the
# rolling speed.
study: two-disk-rotor
description: Campbell diagram and whirl bands of a two-disk rotor on damped bearings
model:
  rotor:
    type: finite_element
    beam: timoshenko
    material: {density: 7810, youngs_modulus: 2.11e11, shear_modulus: 8.12e10}
    sections:
      - {length: 0.56, diameter: 0.01, elements: 28}
    disks:   # 0.8 kg steel disks, 76 mm across, 22.5 mm thick
      - {location: 0.24, mass: 0.8, polar_inertia: 6.52e-4, diametral_inertia: 3.53e-4}
      - {location: 0.32, mass: 0.8, polar_inertia: 6.52e-4, diametral_inertia: 3.53e-4}
    bearings:
      - {location: 0.0, stiffness: 2.0e6, damping: 40}
      - {location: 0.56, stiffness: 2.0e6, damping: 40}
    modes: 4
    damping_ratio: 0.01
    gyroscopic: true
    contact_location: 0.366
    radius: 0.005
  stator: {mass: 0.5, stiffness: 1.2e5, damping: 20}
  contact: {clearance: 0.000376, friction: 0.3}   # r / C_r = 13.3
analyses:
  modal:
    speeds_rpm: {range: [0, 12000, 250]}
    modes: 4
  analytic:
    max_frequency_hz: 600
sweep:
  grid:
    model.rotor.disks[0].mass: [0.8, 1.6]
