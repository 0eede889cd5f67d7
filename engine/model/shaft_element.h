#pragma once
// The finite rotating shaft element of Nelson (1980), "A Finite Rotating Shaft
// Element Using Timoshenko Beam Theory" (J. Mech. Des. 102), in the form of
// Friswell et al., Dynamics of Rotating Machines (2010), Sec. 5.4, for one
// plane of an axisymmetric shaft. Degrees of freedom of the element:
// (u_1, psi_1, u_2, psi_2), the lateral displacement and the slope at its two
// nodes. With Z = x + j y for the displacements and psi = x' + j y' for the
// slopes both planes share these matrices; the gyroscopic moments then enter
// as -j Omega G q' (forward whirl stiffens for Omega > 0).
#include <Eigen/Core>

namespace studyrun::model {

using ElementMatrix = Eigen::Matrix4d;

struct ShaftElementInput {
  double length = 0;          ///< l [m]
  double diameter = 0;        ///< outer [m]
  double inner_diameter = 0;  ///< [m]
  double density = 0;         ///< rho [kg/m^3]
  double youngs_modulus = 0;  ///< E [Pa]
  double shear_modulus = 0;   ///< G [Pa]
  bool timoshenko = true;     ///< false: Euler-Bernoulli (no shear, no rotary inertia)
};

struct ShaftElementMatrices {
  ElementMatrix mass;        ///< consistent translational (+ rotary, Timoshenko) mass
  ElementMatrix stiffness;   ///< bending (+ shear through phi)
  ElementMatrix gyroscopic;  ///< G = rho I_p / (rho I) M_R = 2 M_R of the shaft's own polar inertia
  double phi = 0;            ///< 12 E I / (kappa G A l^2), 0 for Euler-Bernoulli
};

/// Cowper's (1966) shear coefficient of a hollow circular section,
/// kappa = 6 (1 + nu)(1 + m^2)^2 / ((7 + 6 nu)(1 + m^2)^2 + (20 + 12 nu) m^2), m = d_i / d.
double CowperShearCoefficient(double poisson_ratio, double diameter_ratio);

ShaftElementMatrices ShaftElement(const ShaftElementInput& in);

}  // namespace studyrun::model
