# Which design parameter drives the whip onset of the paper's simple shaft
# (Childs & Bhattacharya 2007: 12.04 m pinned shaft, 7 modes, stator 139 kg,
# 3.361e6 N/m)? A Saltelli design over six parameters, each over a plausible
# design range around the paper's value; the analytic model only, with the
# rigid contact of Eq. (12) (the contact stiffness is an axis to show that
# this model does not see it: its total index must come out 0).
#   studyrun run studies/whip-onset-sensitivity.yaml
#   studyrun sensitivity whip-onset-sensitivity.db --output whip.onset_rpm
#   scripts/plot sensitivity whip-onset-sensitivity.db --value whip.onset_rpm
study: whip-onset-sensitivity
description: Sobol indices of the simple shaft's whip onset speed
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
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e9}
analyses:
  analytic:
    max_frequency_hz: 50
    contact_compliance: false    # the rigid contact of Eq. (12): onset = whip frequency x C_r / r
sweep:
  sample:
    method: saltelli
    count: 1024                 # base N: 1024 x (6 + 2) = 8192 cases
    seed: 2007
    axes:
      model.rotor.contact_location: {range: [3.01, 9.03]}        # quarter to three-quarter span
      model.stator.stiffness: {range: [1.68e6, 6.72e6], scale: log}   # half to twice the paper's
      model.stator.mass: {range: [70, 280], scale: log}
      model.rotor.damping_ratio: {range: [0.002, 0.02], scale: log}
      model.contact.friction: {range: [0.15, 0.4]}
      model.contact.stiffness: {range: [1.0e7, 1.0e10], scale: log}
