# A two-impeller centrifugal compressor rotor as a turbomachinery engineer
# first reads it: a 1.1 m steel shaft on two tilting-pad bearings whose
# coefficients change with speed (tables, PCHIP between rows), each bearing on
# a pedestal (the casing's compliance), two impellers and a balance piston
# from their geometry, and the labyrinth seals at the impeller eyes and the
# balance piston, the last one cross-coupled (kxy = -kyx: the destabilising
# swirl of a labyrinth). Anisotropic, cross-coupled, tabulated supports and
# pedestals: every answer comes from the two-plane model (README, "General
# bearings, seals and the two-plane model").
#   studyrun run studies/compressor.yaml
#   studyrun query compressor.db "SELECT k, whirl, round(speed_rpm), round(damping_ratio, 4) FROM critical_speeds"
#   scripts/plot campbell compressor.db --case 1
#   scripts/plot bode compressor.db --case 1
#   scripts/plot mode-shape compressor.db --case 1 --speed 9000
# The impellers are equivalent disks: their mass and inertias of a solid disk
# of the impeller's outer diameter and width at an effective density of
# 3400 kg/m^3 (the flow passages are hollow), about 31 kg each.
study: compressor
description: Two-impeller compressor on tabulated tilting-pad bearings and pedestals - Campbell, shapes, log decrement, critical speeds, unbalance
model:
  rotor:
    type: finite_element
    beam: timoshenko
    material: {density: 7850, youngs_modulus: 2.07e11, poisson_ratio: 0.29}
    sections:
      - {length: 0.15, diameter: 0.09, elements: 3}    # drive-end journal
      - {length: 0.20, diameter: 0.11, elements: 4}
      - {length: 0.40, diameter: 0.12, elements: 8}    # impeller hubs
      - {length: 0.20, diameter: 0.11, elements: 4}    # balance piston
      - {length: 0.15, diameter: 0.09, elements: 3}    # non-drive-end journal
    disks:
      - {location: 0.45, width: 0.07, outer_diameter: 0.42, inner_diameter: 0.12, density: 3400}   # impeller 1
      - {location: 0.62, width: 0.07, outer_diameter: 0.42, inner_diameter: 0.12, density: 3400}   # impeller 2
      - {location: 0.85, width: 0.10, outer_diameter: 0.26, inner_diameter: 0.11}                  # balance piston
    bearings:   # five-pad tilting-pad journals, load between pads: stiffer vertically (x) than horizontally (y)
      - location: 0.05
        speeds_rpm: [4000, 8000, 12000]
        kxx: [1.0e8, 1.4e8, 1.8e8]
        kyy: [0.7e8, 1.0e8, 1.3e8]
        kxy: [5.0e6, 8.0e6, 1.0e7]
        kyx: [-5.0e6, -8.0e6, -1.0e7]
        cxx: [1.5e5, 1.2e5, 1.0e5]
        cyy: [1.8e5, 1.4e5, 1.1e5]
        extrapolate: hold
        pedestal_mass: 250
        pedestal_stiffness: 6.0e8
        pedestal_damping: 3.0e4
      - location: 1.05
        speeds_rpm: [4000, 8000, 12000]
        kxx: [0.9e8, 1.2e8, 1.6e8]
        kyy: [0.6e8, 0.9e8, 1.2e8]
        kxy: [4.0e6, 7.0e6, 9.0e6]
        kyx: [-4.0e6, -7.0e6, -9.0e6]
        cxx: [1.3e5, 1.1e5, 0.9e5]
        cyy: [1.6e5, 1.3e5, 1.0e5]
        extrapolate: hold
        pedestal_mass: 200
        pedestal_stiffness: 5.0e8
        pedestal_damping: 2.5e4
    seals:      # labyrinths: small direct terms, cross-coupling from the swirl
      - {location: 0.40, kxx: 5.0e5, kyy: 5.0e5, kxy: 3.0e5, kyx: -3.0e5, cxx: 600, cyy: 600}     # impeller-1 eye
      - {location: 0.57, kxx: 5.0e5, kyy: 5.0e5, kxy: 3.0e5, kyx: -3.0e5, cxx: 600, cyy: 600}     # impeller-2 eye
      - {location: 0.85, kxx: 4.0e6, kyy: 4.0e6, kxy: 1.5e6, kyx: -1.5e6, cxx: 4000, cyy: 4000}   # balance piston
    modes: 6
    damping_ratio: 0.005
    gyroscopic: true
  contacts:   # the rub planes (analyses.analytic / transient read them; modal and unbalance do not)
    - {location: 0.85, radius: 0.13, clearance: 3.0e-4, friction: 0.2, stator: {type: seal, mass: 15, stiffness: 2.0e8, damping: 2000}}
analyses:
  modal:
    speeds_rpm: {range: [0, 15000, 500]}
    modes: 6
    shapes: true
  unbalance:
    speeds_rpm: {range: [500, 15000, 50]}
    unbalances:   # 6350 W / N g mm per impeller (W = 87 kg per journal, N = 12000 rpm): 46 g mm, in phase
      - {location: 0.45, magnitude: 4.6e-5, phase_deg: 0}
      - {location: 0.62, magnitude: 4.6e-5, phase_deg: 0}
    probes:       # two proximity probes at 90 degrees at each bearing, as a machine is instrumented
      - {location: 0.05, angle_deg: 45}
      - {location: 0.05, angle_deg: 135}
      - {location: 1.05, angle_deg: 45}
      - {location: 1.05, angle_deg: 135}
