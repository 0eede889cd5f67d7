#pragma once
// The eight linear coefficients of a bearing or seal record (model.h,
// Bearing), with the isotropic shorthand resolved: the force on the shaft is
//   (f_x, f_y) = -K (x, y) - C (x', y'),  K = [kxx kxy; kyx kyy], C = [cxx cxy; cyx cyy]
// (Friswell et al., Dynamics of Rotating Machines, 2010, Eq. 5.109).
#include <string>

#include <Eigen/Core>

#include "engine/model/model.h"

namespace studyrun::model {

struct SupportCoefficients {
  Eigen::Matrix2d k = Eigen::Matrix2d::Zero();  ///< [N/m]
  Eigen::Matrix2d c = Eigen::Matrix2d::Zero();  ///< [N s/m]
  /// Mean direct stiffness (kxx + kyy) / 2 and damping (cxx + cyy) / 2: what
  /// the one-plane model of the rotor carries (exact for an isotropic record).
  double MeanStiffness() const { return 0.5 * (k(0, 0) + k(1, 1)); }
  double MeanDamping() const { return 0.5 * (c(0, 0) + c(1, 1)); }
};

/// The record's coefficients: `stiffness`/`damping` as kxx = kyy, cxx = cyy
/// (plus the eight named ones, which a valid record leaves 0 then); for a
/// table, its first row's.
SupportCoefficients Coefficients(const Bearing& b);

/// The coefficients at running speed `speed_rpm`: a table's PCHIP
/// interpolant (pchip.h) of each coefficient, its end rows' values outside
/// its speeds when it holds, else std::invalid_argument; a record of
/// constants is Coefficients(b).
SupportCoefficients CoefficientsAt(const Bearing& b, double speed_rpm);

/// "" when speed_rpm lies in the record's table (or it holds, or has none),
/// else the rule it breaks.
std::string CheckTableCovers(const Bearing& b, double speed_rpm);

/// Equal direct terms and no cross terms, and constant (a table against
/// speed is the two-plane model's, whatever its rows): the one-plane complex
/// model (Z = x + j y) holds it exactly.
bool IsIsotropic(const Bearing& b);

/// Every bearing and seal of the rotor isotropic: the one-plane model is
/// exact for it (the fast path); otherwise the two-plane model (two_plane.h).
bool HasIsotropicSupports(const FiniteElementRotor& rotor);
/// Every bearing's and seal's coefficients are isotropic (pedestals aside).
bool HasIsotropicCoefficients(const FiniteElementRotor& rotor);

/// "" when the record names the shorthand or the eight coefficients, not
/// both, else the rule it breaks.
std::string CheckCoefficientForms(const Bearing& b);

}  // namespace studyrun::model
