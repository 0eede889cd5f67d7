#pragma once
// Rotors the modal and unbalance tests share: studies/two-disk-rotor.yaml's
// rotor on any mesh, and a Jeffcott rotor.
#include "engine/model/model.h"
#include "engine/model/model.h"

namespace studyrun::analytic::examples {

inline model::Model TwoDiskRotor(int elements, double bearing_damping = 40, double damping_ratio = 0.01,
                                 bool gyroscopic = true) {
  model::Model m;
  model::FiniteElementRotor fe;
  fe.beam = model::BeamTheory::kTimoshenko;
  fe.density = 7810;
  fe.youngs_modulus = 2.11e11;
  fe.shear_modulus = 8.12e10;
  fe.sections = {{0.56, 0.01, 0, elements}};
  fe.disks = {{0.24, 0.8, 6.52e-4, 3.53e-4}, {0.32, 0.8, 6.52e-4, 3.53e-4}};
  fe.bearings = {{0.0, 2.0e6, bearing_damping}, {0.56, 2.0e6, bearing_damping}};
  fe.modes = 4;
  fe.damping_ratio = {damping_ratio};
  fe.gyroscopic = gyroscopic;
  fe.contact_location = 0.366;
  fe.imbalance_location = 0.366;
  m.rotor.kind = fe;
  m.rotor.radius = 0.005;
  return m;
}

inline model::Model Jeffcott(double mass, double stiffness, double damping) {
  model::Model m;
  m.rotor.kind = model::JeffcottRotor{mass, stiffness, damping};
  m.rotor.radius = 0.1;
  return m;
}

}  // namespace studyrun::analytic::examples
