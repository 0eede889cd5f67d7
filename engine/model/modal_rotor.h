#pragma once
// The modal description of a rotor at the contact: what the analytic and the
// transient analyses see. Any rotor model (Jeffcott, uniform Euler beam, later
// a finite-element rotor) reduces to this: mass-normalised modes with natural
// frequency omega_ni, mode-shape value Phi_i(b) at the contact (and at the
// imbalance plane), and modal damping ratio zeta_i.
#include <vector>

#include "engine/model/model.h"

namespace studyrun::model {

struct Mode {
  double natural_frequency = 0;  ///< omega_ni [rad/s]
  double shape_at_contact = 0;   ///< Phi_i(b) [1/sqrt(kg)], mass-normalised
  double shape_at_imbalance = 0; ///< Phi_i(z_u) [1/sqrt(kg)]
  double damping_ratio = 0;      ///< zeta_i [-]
};

struct ModalRotor {
  std::vector<Mode> modes;
};

/// Jeffcott: one mode, omega_n = sqrt(k/m), Phi = 1/sqrt(m), zeta = c / (2 sqrt(k m)).
/// Uniform pinned-pinned beam, Eq. (20): Phi_i(z) = sqrt(2/(rho A L)) sin(i pi z/L),
/// omega_ni = sqrt(EI/(rho A)) (i pi/L)^2.
ModalRotor MakeModalRotor(const Rotor& rotor);

/// Cross-section area and second moment of area of a hollow circular shaft.
double SectionArea(const UniformBeamRotor& beam);
double SectionInertia(const UniformBeamRotor& beam);

}  // namespace studyrun::model
