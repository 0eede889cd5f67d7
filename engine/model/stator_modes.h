#pragma once
// Natural frequencies and modes of the stator types with mass (contract
// section "Stator types"), shared by the analytic receptance (undamped poles,
// sampling around resonances) and the transient (its fastest motion).
#include <vector>

#include <Eigen/Core>

#include "engine/model/model.h"

namespace studyrun::model {

/// Undamped modes of Bartha's nested chain: M = diag(m_i), K tridiagonal with
/// spring i between layers i and i + 1 (the last to ground); C has K's
/// pattern with the dampers. Mass-normalised shapes (columns), layer 1 first.
struct ChainModes {
  Eigen::VectorXd w2;       ///< omega_j^2 [rad^2/s^2], ascending
  Eigen::MatrixXd shapes;   ///< phi_j, phi_j^T M phi_j = 1
  Eigen::MatrixXd damping;  ///< C of the chain [N s/m]
};
ChainModes NestedChainModes(const std::vector<StatorLayer>& layers);

/// The stator's natural frequencies [rad/s] (undamped): sqrt(k_s/m_s) of a
/// point mass, each mode of a modal stator, each of a nested chain's; none
/// for a massless or rotor-only stator.
std::vector<double> StatorNaturalFrequencies(const Stator& stator);

}  // namespace studyrun::model
