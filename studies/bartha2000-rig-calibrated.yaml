# Bartha's (2000) rig, calibrated: studies/bartha2000-rig.yaml with its two
# unknowns that matter fitted to two figures Childs & Bhattacharya (2007)
# state, so the rest of what it gives is a prediction on a fitted rotor.
#
# Fitted (scripts/calibrate-bartha: Newton on ln d, ln M from the
# assumption-only values, each step an analytic run of n = 1 and n = 7):
#   the shaft's diameter d (its bending stiffness) and the disk's mass M
#   (the modal mass at the contact), to
#   - the seven-mode whirl band's start, 50 Hz (Fig. 10: "50-653 Hz"), and
#   - the one-mode whip, 1600 Hz (Table 1, n = 1).
#   d = 0.03639 m, M = 6.274 kg (the assumption-only rotor: 0.055 m, 9.87 kg).
# Predicted out of sample: the seven-mode whip (paper 653 Hz), the whip onset
# (paper 78 rpm) and the transient whip (paper 653 Hz at constant speed).
# The disk keeps its radius (0.1 m, the contact radius) and steel density:
# its thickness (25.4 mm) and inertias follow M. Everything else is as in
# studies/bartha2000-rig.yaml, with the reasons given there.
study: bartha2000-rig-calibrated
description: Bartha's rig calibrated to the band start (50 Hz) and the one-mode whip (1600 Hz)
model:
  rotor:
    type: finite_element
    beam: timoshenko
    material:
      density: 7850             # assumed: steel
      youngs_modulus: 2.0e11    # assumed: steel
      poisson_ratio: 0.3        # assumed: steel
    sections:                   # fitted d = 0.03639 m: modes at 45.1, 265, 499, 817, 1465, 1575,
      - {length: 0.5, diameter: 0.03639, elements: 20}   # 2894 Hz (six below 2260 Hz, the
      - {length: 0.5, diameter: 0.03639, elements: 20}   # paper says five)
    disks:                      # fitted M = 6.274 kg; r = 0.1 m, h = M/(rho pi r^2) = 25.4 mm,
      # I_p = M r^2/2, I_d = M (3 r^2 + h^2)/12
      - {location: 0.5, mass: 6.274, polar_inertia: 0.03137, diametral_inertia: 0.01602}
    bearings:                   # assumed: rigid supports (1e10 N/m), the paper's pinned ends
      - {location: 0, stiffness: 1.0e10}
      - {location: 1.0, stiffness: 1.0e10}
    modes: 7
    damping_ratio: 0.031        # stated
    contact_location: 0.5       # stated: the disk rubs, b ~ L/2
    radius: 0.1                 # assumed (the disk's radius above)
    polar_inertia: 0            # swept below: 0 = constant speed, else the free, decelerating rotor
  stator:
    mass: 15                    # stated
    stiffness: 3.0246e9         # stated: 15 kg at 2260 Hz, k = m (2 pi 2260)^2
    damping: 21300              # stated: 5 %, c = 2 zeta sqrt(k m)
  contact:
    clearance: 2.0e-4           # stated: r / C_r = 500
    friction: 0.3               # assumed: dry steel on steel
    law: hunt_crossley
    exponent: 1.0               # swept below (1.0: a linear contact law)
    stiffness: 3.0e12           # swept below
    damping: 2.0e6              # swept below
analyses:
  analytic:
    max_frequency_hz: 2000      # Fig. 10's range
    curve_points: 2000          # mu*(Omega) for Fig. 10 (scripts/plot friction-curve)
  transient:
    speeds_rpm: [900, 2400]     # two of Table 1's speeds, far above the whip onset (~50 rpm); the
                                # one-mode case rolls at 7-50 kHz, costly at 8200 rpm and no result
    duration_s: 0.05            # 21 whip periods at 418 Hz; a free rotor has slowed below the onset by then
    settle_fraction: 0.5
    track_windows: 50           # 1 ms windows: the whip frequency while the free rotor decelerates
    initial:                    # on the analytic whip orbit: from the kicked start of the
      from: analytic            # assumption-only study this thinner rotor rolls at ~7.5 kHz instead
sweep:
  zip:
    # 1: one mode, very stiff contact, constant speed (Table 1's n = 1 column)
    # 2: seven modes, very stiff contact, constant speed (n = 7; simulated 653 Hz)
    # 3: seven modes, Hertz contact, free rotor decelerated by friction (simulated 492-614 Hz)
    model.rotor.modes: [1, 7, 7]
    # very stiff: 3e12 N/m = 1000 k_s, so the clearance stays C_r. Hertz: steel on steel
    # (E* = 1.1e11 Pa), a rim crowned to its radius in a bore 0.2 mm larger (R_eff ~ 2.2 m):
    # k_NL = (4/3) E* sqrt(R_eff) = 2.2e11 N/m^1.5, exponent 1.5.
    model.contact.stiffness: [3.0e12, 3.0e12, 2.2e11]
    model.contact.exponent: [1.0, 1.0, 1.5]
    # damping: assumed, dissipative impacts (Hunt-Crossley c = 1.5 alpha k, alpha = 0.2 s/m, for the Hertz contact)
    model.contact.damping: [2.0e6, 2.0e6, 6.6e10]
    # the free rotor's polar inertia: the disk's 0.0314 plus the shaft's 0.0014 kg m^2
    model.rotor.polar_inertia: [0, 0, 0.0327]
