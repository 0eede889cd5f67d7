#pragma once
// The finite-element rotor: its mesh, its assembled matrices (one plane; the
// rotor is axisymmetric, so Z = x + j y carries both) and its reduction to the
// modal description the analyses read (contract: "Finite-element rotor").
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/model/band_matrix.h"
#include "engine/model/modal_rotor.h"
#include "engine/model/model.h"

namespace studyrun::model {

/// Nodes at z = 0, at every section end and `elements` equal elements inside
/// each section, plus one wherever a disk, bearing, contact or imbalance
/// location falls between nodes (within 1e-9 of the rotor length of a node
/// is that node).
struct FeMesh {
  std::vector<double> nodes;     ///< z of each node [m], ascending
  std::vector<int> section_of;   ///< section of element e (between nodes e and e + 1)
  double length = 0;
  /// The node at z (the mesh has one there by construction).
  int NodeAt(double z) const;
};
FeMesh BuildMesh(const FiniteElementRotor& rotor);

/// The assembled model of one plane: degree of freedom 2i is the displacement
/// of node i, 2i + 1 its slope. M q'' + (C - j Omega G) q' + K q = F.
struct FeMatrices {
  FeMesh mesh;
  BandMatrix mass, stiffness, damping, gyroscopic;
  int dofs() const { return mass.size(); }
};
FeMatrices Assemble(const FiniteElementRotor& rotor);

/// The physical side of a reduction: the assembled model and the mode shapes
/// (column i of phi is mode i of the ModalRotor, with its sign).
struct FeModeShapes {
  FeMatrices fe;
  Eigen::MatrixXd phi;
};
/// The undamped, non-rotating modes of the one-plane model (K with each
/// bearing's and seal's mean direct stiffness): omega_i^2 ascending, and the
/// mass-normalised shapes (signed as ReduceFiniteElementRotor's), the
/// `rotor.modes` lowest or (all_modes) every one. Throws as it does.
struct ModalBasis {
  FeMatrices fe;
  Eigen::VectorXd lambda;
  Eigen::MatrixXd shapes;
};
ModalBasis SolveModalBasis(const FiniteElementRotor& rotor, bool all_modes);

/// Reduces the rotor to its `rotor.modes` lowest undamped, non-rotating
/// bending modes (mass-normalised; Phi_i(b) >= 0), with the bearings' damping
/// and (gyroscopic: true) the gyroscopic matrix projected on them as full
/// matrices. `all_modes` keeps every mode of the mesh instead (the modal
/// analysis's full model). `shapes`, when given, receives the matrices and
/// the mode shapes. Throws std::invalid_argument for a rotor that is free to
/// move as a rigid body.
ModalRotor ReduceFiniteElementRotor(const FiniteElementRotor& rotor, bool all_modes = false,
                                    FeModeShapes* shapes = nullptr);

/// "" when the bearings hold the rotor (springs of stiffness > 0 at two or
/// more nodes, which makes K positive definite), else why not.
std::string CheckSupports(const FiniteElementRotor& rotor, const FeMesh& mesh);

/// "" when every entry of the assembled stiffness and mass matrices is finite,
/// else which material value overflows them and why.
std::string CheckFinite(const FiniteElementRotor& rotor, const FeMatrices& fe);

/// "" when the mesh has at least `rotor.modes` degrees of freedom, else the rule.
std::string CheckModeCount(const FiniteElementRotor& rotor, const FeMesh& mesh);

}  // namespace studyrun::model
