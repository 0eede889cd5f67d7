# The two-disk rotor of two-disk-rotor.yaml read as a machinery engineer
# reads a rotor first: its Campbell diagram with the critical speeds, log
# decrements and mode shapes (analyses.modal), and its response to an
# unbalance on the first disk (analyses.unbalance): 0.8 kg at 20 um of
# eccentricity, 1.6e-5 kg m (ISO 21940 grade G6.3 at ~3000 rpm), read by two
# probes at 90 degrees on that disk and one at the rub plane, with the loads
# on both bearings.
#   scripts/plot campbell two-disk-unbalance.db --case 1
#   scripts/plot bode two-disk-unbalance.db --case 1
#   scripts/plot polar two-disk-unbalance.db --case 1
#   scripts/plot mode-shape two-disk-unbalance.db --case 1 --speed 3000
study: two-disk-unbalance
description: Campbell diagram, critical speeds, mode shapes and unbalance response of the two-disk rotor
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
  contact: {clearance: 0.000376, friction: 0.3}
analyses:
  static: {gravity: true}   # the sag and bearing loads under the rotor's weight
  modal:
    speeds_rpm: {range: [0, 12000, 250]}
    modes: 4
    shapes: true
  unbalance:
    speeds_rpm: {range: [100, 12000, 10]}   # 10 rpm: the first peak is 25 rpm wide (2 zeta N)
    unbalances:
      - {location: 0.24, magnitude: 1.6e-5, phase_deg: 0}
    probes:
      - {location: 0.24, angle_deg: 0}
      - {location: 0.24, angle_deg: 90}
      - {location: 0.366, angle_deg: 0}
