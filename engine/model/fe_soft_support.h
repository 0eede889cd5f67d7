#pragma once
// The modes of a finite-element rotor on bearings so soft that the direct
// solve cannot resolve them (issue 19, item 7). The inverted dense solve
// M x = (1/lambda) K x has an absolute error ~ eps / lambda_1 in 1/lambda,
// so a bending mode's lambda_i is off by ~ eps lambda_i / lambda_1: on
// 1e-10 N/m bearings lambda_1 (a rigid-body motion on the bearings) is ~1e16
// below the first bending mode and every frequency is noise. The shaft's own
// stiffness vanishes exactly on its two rigid-body motions R (translation,
// tilt), so the problem is split on R and its M-orthogonal complement N: the
// rigid pair from the 2 x 2 problem of the bearings alone with the
// complement's Schur correction (exact to (lambda_r / lambda_e)^2), the
// bending modes from the complement, where the shaft is positive definite
// and well conditioned, each with its first-order share of the other space.
#include <vector>

#include <Eigen/Core>

#include "engine/model/band_matrix.h"
#include "engine/model/fe_eigen.h"

namespace studyrun::model {

/// The shaft's rigid-body motions in one plane at nodes z_i (displacement
/// 2i, slope 2i + 1): translation (1, 0) and tilt about the mid-length
/// (z_i - z_c, 1). Every shaft element's stiffness vanishes on both.
Eigen::MatrixXd RigidBodyMotions(const std::vector<double>& nodes);

/// True when the bearings (stiffness `bearings`, K = shaft + bearings) hold
/// the two rigid-body motions more than 1e6 below the first bending mode in
/// lambda = omega^2 (1e3 in frequency), where the direct solve would lose
/// more than ~1e-10 of the bending modes: a Rayleigh-Ritz bound of the
/// rigid pair and a Sturm count of K - sigma M; or when both rigid motions lie
/// below the round-off of the shaft's entries (a shaft far stiffer than any
/// material, where that count is noise too).
bool SupportsTooSoftForDirectSolve(const BandMatrix& stiffness, const BandMatrix& mass, const BandMatrix& bearings,
                                   const Eigen::MatrixXd& rigid);

/// The `count` lowest modes by the split above (dense; for the case
/// SupportsTooSoftForDirectSolve accepts).
LowestModes SolveSoftlySupportedModes(const BandMatrix& stiffness, const BandMatrix& mass, const BandMatrix& bearings,
                                      const Eigen::MatrixXd& rigid, int count);

/// The `count` lowest modes of a rotor on its bearings (K = shaft +
/// `bearings`): the direct solve (fe_eigen.h), or the split above when the
/// bearings are too soft for it. Throws std::invalid_argument naming the
/// bearing when neither resolves the modes (a vanishing bearing beside a
/// stiff one: the mode it holds lies below the round-off of K).
LowestModes SolveSupportedRotorModes(const BandMatrix& stiffness, const BandMatrix& mass, const BandMatrix& bearings,
                                     const Eigen::MatrixXd& rigid, int count);

}  // namespace studyrun::model
