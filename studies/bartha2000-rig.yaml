# Bartha's (2000) rig as Childs & Bhattacharya (2007) describe it (their
# Fig. 9): Table 1's rows "Bartha's case" (analytic whip 1600 Hz with one
# mode, 653 Hz with seven; simulated 653 Hz at constant speed with a very
# stiff contact, and 492-614 Hz at 900-8200 rpm with a compliant
# Hunt-Crossley contact and the decelerating friction torque) and Fig. 10.
#
# Stated by the paper: a rotor about 1 m long with a disk at the centre that
# rubs (b ~ L/2); stator 15 kg at 2260 Hz; damping ratios 3.1 % (rotor) and
# 5 % (stator); r/C_r = 500; five rotor bending modes below 2260 Hz.
# Everything else is an assumption, each with its reason beside it. No value
# was fitted to an output: every figure this study gives is a prediction.
study: bartha2000-rig
description: Bartha's rig (Childs & Bhattacharya 2007, Table 1 and Fig. 10)
model:
  rotor:
    type: finite_element
    beam: timoshenko
    material:
      density: 7850             # assumed: steel
      youngs_modulus: 2.0e11    # assumed: steel
      poisson_ratio: 0.3        # assumed: steel
    sections:                   # assumed d = 0.055 m: the round diameter that puts exactly five
      - {length: 0.5, diameter: 0.055, elements: 20}   # bending modes below 2260 Hz (76, 407, 764,
      - {length: 0.5, diameter: 0.055, elements: 20}   # 1319, 2143 Hz; the sixth at 2390 Hz)
    disks:                      # assumed: a steel disk of radius r = 0.1 m and 40 mm thickness
      - {location: 0.5, mass: 9.87, polar_inertia: 0.0493, diametral_inertia: 0.0260}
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
    speeds_rpm: [900, 1500, 2400, 8200]  # Table 1's speeds, all far above the whip onset (~73 rpm)
    duration_s: 0.05            # 30 whip periods; a free rotor has slowed below the onset by then
    settle_fraction: 0.5
    track_windows: 50           # 1 ms windows: the whip frequency while the free rotor decelerates
    initial:                    # just touching, kicked backward at the analytic whip frequency
      eccentricity: 1.001
      precession_hz: -610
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
    # the free rotor's polar inertia: the disk's 0.0493 plus the shaft's 0.0066 kg m^2
    model.rotor.polar_inertia: [0, 0, 0.056]
