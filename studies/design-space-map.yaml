# Design-space map: how the whip frequency and the first whirl band move with
# the contact location, the number of rotor modes kept, the modal damping and
# the contact stiffness, for the paper's simple shaft (Childs & Bhattacharya
# 2007). The analytic model (Eqs. 12, 27) gives bands and whip for every case;
# a short transient at 360 rpm (above every whip onset here) shows the whip
# actually reached and how a softer contact lowers it.
#   scripts/plot map design-space-map.db --x rotor_contact_location --y rotor_modes
#   studyrun query design-space-map.db "SELECT rotor_modes, rotor_contact_location, round(avg(whip_hz), 3)
#       FROM whip JOIN cases USING (case_id) GROUP BY 1, 2 ORDER BY 1, 2"
study: design-space-map
description: Whip frequency and whirl band over contact location x modes x damping x contact stiffness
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
    speeds_rpm: [360]
    duration_s: 20
    settle_fraction: 0.75
    initial:
      eccentricity: 1.0005
      precession_hz: -5
sweep:
  grid:
    model.rotor.contact_location: {linspace: [1.505, 6.02, 7]}   # L/8 .. L/2
    model.rotor.modes: [1, 3, 7]
    model.rotor.damping_ratio: [0.005, 0.02]
    model.contact.stiffness: {logspace: [1.0e7, 1.0e9, 3]}
