#pragma once
// The lowest modes of a finite-element rotor, K x = lambda M x, with K and M
// banded (each shaft element couples two neighbouring nodes: half-bandwidth
// 3). Small meshes and requests for every mode are solved dense; otherwise a
// shift-invert Lanczos iteration (banded Cholesky of K, full
// M-reorthogonalisation) with Rayleigh-Ritz through Eigen's dense generalised
// self-adjoint solver, checked twice: every kept Ritz pair's residual, and a
// Sturm count (the inertia of K - sigma M) proving that no mode below the
// highest kept one was missed. If a check fails, the dense solver answers.
#include <Eigen/Core>

#include "engine/model/band_matrix.h"

namespace studyrun::model {

struct LowestModes {
  Eigen::VectorXd lambda;  ///< omega_i^2, ascending
  Eigen::MatrixXd shapes;  ///< mass-normalised, one column per mode
  bool iterative = false;  ///< found by the checked Lanczos iteration (else the dense solver)
};

/// The `count` lowest modes. Throws std::invalid_argument when K is not
/// positive definite (a rotor free to move).
LowestModes SolveLowestModes(const BandMatrix& stiffness, const BandMatrix& mass, int count);

/// The number of eigenvalues of K x = lambda M x below sigma (a Sturm count).
int CountEigenvaluesBelow(const BandMatrix& stiffness, const BandMatrix& mass, double sigma);

/// The same by the dense solver alone (the reference for the iterative path).
LowestModes SolveLowestModesDense(const BandMatrix& stiffness, const BandMatrix& mass, int count);

}  // namespace studyrun::model
