# Rub at the seals of studies/compressor.yaml's rotor, each seal alone and
# all together: which seal whips first? The paper's closing advice ("separate
# whirl-whip analysis would be appropriate for all possible rub locations")
# and Childs & Kumar's two families of simultaneous rolling (GT2011-45081),
# in one case with three contacts: the impeller-1 eye seal, the impeller-2
# eye seal and the balance piston.
#   studyrun run studies/compressor-seal-rub.yaml
#   studyrun query compressor-seal-rub.db "SELECT family, round(whip_hz, 1), round(onset_rpm) FROM contact_whip ORDER BY onset_rpm"
#   studyrun query compressor-seal-rub.db "SELECT speed_rpm, contact, regime, round(precession_hz, 1), round(contact_fraction, 2) FROM transient_contacts"
# The rub analyses read constant coefficients on one modal rotor: the
# bearings at their design-speed values (the tables' 12000 rpm row, the
# direct terms' mean: the several-contact receptance matrix holds isotropic
# supports), on a rigid casing (no pedestals), the labyrinths' direct terms
# only. All three contacts have r / C_r = 300, so the in-phase and anti-phase
# families exist.
study: compressor-seal-rub
description: Rub at the impeller-eye and balance-piston seals of the compressor rotor, each alone and all together
model:
  rotor:
    type: finite_element
    beam: timoshenko
    material: {density: 7850, youngs_modulus: 2.07e11, poisson_ratio: 0.29}
    sections:
      - {length: 0.15, diameter: 0.09, elements: 3}
      - {length: 0.20, diameter: 0.11, elements: 4}
      - {length: 0.40, diameter: 0.12, elements: 8}
      - {length: 0.20, diameter: 0.11, elements: 4}
      - {length: 0.15, diameter: 0.09, elements: 3}
    disks:
      - {location: 0.45, width: 0.07, outer_diameter: 0.42, inner_diameter: 0.12, density: 3400}
      - {location: 0.62, width: 0.07, outer_diameter: 0.42, inner_diameter: 0.12, density: 3400}
      - {location: 0.85, width: 0.10, outer_diameter: 0.26, inner_diameter: 0.11}
    bearings:
      - {location: 0.05, stiffness: 1.55e8, damping: 1.05e5}
      - {location: 1.05, stiffness: 1.40e8, damping: 0.95e5}
    seals:
      - {location: 0.40, stiffness: 5.0e5, damping: 600}
      - {location: 0.57, stiffness: 5.0e5, damping: 600}
      - {location: 0.85, stiffness: 4.0e6, damping: 4000}
    modes: 6
    damping_ratio: 0.005
    gyroscopic: true
  contacts:   # each seal's ring on its compliant mount in the casing
    - {location: 0.40, radius: 0.06, clearance: 2.0e-4, friction: 0.2, stator: {type: seal, mass: 5, stiffness: 5.0e7, damping: 500}}
    - {location: 0.57, radius: 0.06, clearance: 2.0e-4, friction: 0.2, stator: {type: seal, mass: 5, stiffness: 5.0e7, damping: 500}}
    - {location: 0.85, radius: 0.13, clearance: 4.3333333333333e-4, friction: 0.2, stator: {type: seal, mass: 15, stiffness: 2.0e8, damping: 2000}}
sweep:
  zip:   # the same friction at every seal: 0.2 (steel on a clean abradable), 0.5, 1.0 (galling)
    model.contacts[0].friction: [0.2, 0.5, 1.0]
    model.contacts[1].friction: [0.2, 0.5, 1.0]
    model.contacts[2].friction: [0.2, 0.5, 1.0]
analyses:
  analytic: {}
  transient:   # every contact active; a radial impact at the first contact starts the rub
    speeds_rpm: [3000, 12000]
    duration_s: 0.3
    initial: {impact_velocity: 0.5}
