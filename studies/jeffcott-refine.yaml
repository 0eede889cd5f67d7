# Where does rolling whirl start and where does it turn into whip? The
# paper's Jeffcott rotor (Black's model: 1171 kg, 2.832e5 N/m) against its
# 139 kg stator, run at five speeds over 30-360 rpm, then refined
# (sweep.refine) until both boundaries are bracketed to 1.65 rpm (0.5 % of the
# range): 17 runs where a uniform grid at that resolution needs 201.
#   studyrun run studies/jeffcott-refine.yaml
#   studyrun query jeffcott-refine.db "SELECT * FROM regime_boundaries"
#   scripts/plot map jeffcott-refine.db --x speed_rpm --y rotor_mass
study: jeffcott-refine
description: the whirl and whip boundaries of Black's Jeffcott rotor, found by refinement
model:
  rotor: {type: jeffcott, mass: 1171, stiffness: 2.832e5, damping: 182, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e9}
analyses:
  analytic: {max_frequency_hz: 20}
  transient:
    speeds_rpm: {linspace: [30, 360, 5]}
    duration_s: 10
    initial: {from: analytic}
sweep:
  refine:
    axis: analyses.transient.speeds_rpm
    tolerance: 1.65
    max_runs: 40
