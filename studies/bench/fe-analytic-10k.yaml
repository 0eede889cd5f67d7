# Benchmark: 10,000 analytic cases over a finite-element rotor (the simple
# shaft as 20 Timoshenko elements with a disk, on two bearings): disk mass x
# contact location x bearing stiffness. Each case meshes, assembles and
# reduces its rotor, then finds its whirl bands.
#   scripts/bench-study studies/bench/fe-analytic-10k.yaml 5
study: fe-analytic-10k
model:
  rotor:
    type: finite_element
    material: {density: 7833, youngs_modulus: 2.068e11, poisson_ratio: 0.3}
    sections:
      - {length: 12.04, diameter: 0.1778, elements: 20}
    disks:
      - {location: 4.0, mass: 200, polar_inertia: 10, diametral_inertia: 5}
    bearings:
      - {location: 0.3, stiffness: 1.0e8}
      - {location: 11.74, stiffness: 1.0e8}
    modes: 5
    damping_ratio: 0.005
    contact_location: 6.02
    radius: 0.0889
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25}
analyses:
  analytic:
    max_frequency_hz: 50
sweep:
  grid:
    model.rotor.disks[0].mass: {linspace: [50, 1000, 20]}
    model.rotor.contact_location: {linspace: [2.0, 10.0, 25]}
    model.rotor.bearings[0].stiffness: {logspace: [1.0e6, 1.0e9, 20]}
