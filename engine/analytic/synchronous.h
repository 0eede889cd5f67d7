#pragma once
// Black's synchronous full-annular rub (the paper's Eqs. 4-7): the rotor
// precesses forward at the running speed omega, in permanent contact, with a
// slipping Coulomb force f = mu N. With Z = z e^{j omega t} and
// gamma = omega t - xi, the clearance condition is, Eq. (6),
//   C_r + [alpha(omega) + beta(omega)] (N + j mu N) = alpha_u(omega) m a omega^2 e^{j xi},
// with alpha_u the rotor receptance from the imbalance plane to the contact
// (= alpha for a Jeffcott rotor). Taking the modulus gives a quadratic in N;
// every positive root is a synchronous-rub solution, with its phase xi.
// A compliance gamma along the normal only (a rotor-only stator's 1 / k_s, a
// linear contact spring) adds gamma N to the left side.
#include <vector>

#include "engine/analytic/receptance.h"

namespace studyrun::analytic {

struct SynchronousRub {
  double normal_force_n;  ///< N > 0
  double phase_rad;       ///< xi, angle from the imbalance to the contact direction
};

/// Solutions at running speed omega [rad/s] for imbalance m*a [kg m],
/// clearance C_r [m], friction mu and normal compliance gamma [m/N]: none,
/// one, or two (then the larger N first).
std::vector<SynchronousRub> SolveSynchronousRub(const Receptance& s, double omega, double imbalance, double clearance,
                                                double mu, double normal_compliance = 0);

}  // namespace studyrun::analytic
